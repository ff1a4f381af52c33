# Foxglove reads our messages: every IDL family parses with @foxglove/omgidl-parser, and the CDR that
# Fast DDS writes for every topic type decodes with @foxglove/omgidl-serialization to the values put in.
# Needs node; the pinned packages come from `npm ci` in this directory (once; node_modules/ is reused).
add_executable(foxglove_cdr_fixtures cdr_fixtures.cpp)
target_link_libraries(foxglove_cdr_fixtures PRIVATE mavstack::idl mavstack_test_support)

find_program(NODE node)
find_program(NPM npm)
if(NOT NODE)
  message(WARNING "node not found: the foxglove_idl_decode test will fail until Node.js is installed")
endif()
# A missing node or npm is passed on as NODE-NOTFOUND/NPM-NOTFOUND: run.sh then fails with a clear message.
add_test(NAME foxglove_idl_decode
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:foxglove_cdr_fixtures> ${NODE} ${NPM})
set_tests_properties(foxglove_idl_decode PROPERTIES TIMEOUT 300)
