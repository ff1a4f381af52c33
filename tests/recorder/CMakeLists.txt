# The recorder end to end: `mav record` (Cyclone DDS) records a real-time flight of the stack (Fast DDS);
# @mcap/core with @mcap/support's decompressors, @foxglove/omgidl-parser and @foxglove/omgidl-serialization
# (pinned, `npm ci` here once) read the files (zstd and lz4): complete after SIGINT, readable up to the last
# chunk after SIGKILL, derived Foxglove channels equal to their samples, the shipped layout resolvable.
find_program(NODE node)
find_program(NPM npm)
# A missing node or npm is passed on as NODE-NOTFOUND/NPM-NOTFOUND: run.sh then fails with a clear message.
add_test(NAME recorder_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:mav> ${NODE} ${NPM} 98)
# A real-time flight: alone, so that a loaded machine does not make the flight itself fail.
set_tests_properties(recorder_end_to_end PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Fast DDS writers and a Cyclone DDS observer: counted by vendor, and the process gate of `mav fly --record`.
# observer_peer is a second observer, in a process of its own.
add_executable(observer_peer observer_peer.cpp)
target_link_libraries(observer_peer PRIVATE mavstack::recorder)
target_include_directories(observer_peer PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_executable(observer_match_test observer_match_test.cpp)
target_link_libraries(observer_match_test PRIVATE mavstack::recorder mavstack::builtin mavstack::runtime mavstack::dds
                                                  mavstack::config mavstack_test_support GTest::gtest_main)
target_compile_definitions(observer_match_test PRIVATE MAVSTACK_OBSERVER_PEER="$<TARGET_FILE:observer_peer>")
add_dependencies(observer_match_test observer_peer)
gtest_discover_tests(observer_match_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 120)
