# Recorder: MCAP writer (pure C++) and a Cyclone DDS participant that records the stack's topics with it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # Debian: libzstd-dev
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)    # Debian: liblz4-dev
add_library(mavstack_mcap src/mcap_writer.cpp src/mcap_reader.cpp src/mcap_compression.cpp)
add_library(mavstack::mcap ALIAS mavstack_mcap)
target_include_directories(mavstack_mcap PUBLIC include)
target_link_libraries(mavstack_mcap PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)

find_package(CycloneDDS REQUIRED)
if(NOT TARGET mavstack_idl_cyclone)
  message(FATAL_ERROR "the recorder needs Cyclone DDS and idlc (cyclonedds-dev)")
endif()
# Table of the idlc descriptors, regenerated whenever the IDL changes.
set(cyclone_gen ${CMAKE_BINARY_DIR}/idl/gen_cyclone)
set(descriptors ${CMAKE_CURRENT_BINARY_DIR}/gen/cyclone_descriptors.c)
file(GLOB idl_sources CONFIGURE_DEPENDS ${MAVSTACK_SOURCE_DIR}/idl/mavstack/msg/*.idl)
add_custom_command(
  OUTPUT ${descriptors}
  COMMAND ${CMAKE_COMMAND} -DGEN_DIR=${cyclone_gen} -DOUT=${descriptors}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gen_cyclone_descriptors.cmake
  DEPENDS ${idl_sources} ${CMAKE_CURRENT_SOURCE_DIR}/gen_cyclone_descriptors.cmake
  COMMENT "table of Cyclone topic descriptors"
  VERBATIM)
set_source_files_properties(${descriptors} PROPERTIES GENERATED TRUE COMPILE_OPTIONS "-w")

add_library(mavstack_recorder src/recorder.cpp ${descriptors})
add_library(mavstack::recorder ALIAS mavstack_recorder)
add_dependencies(mavstack_recorder mavstack_idl_cyclone)
target_include_directories(mavstack_recorder PUBLIC include)
# Cyclone's headers are not -Wpedantic clean: SYSTEM keeps our warnings on our code only.
target_include_directories(mavstack_recorder SYSTEM PRIVATE ${cyclone_gen}
  $<TARGET_PROPERTY:CycloneDDS::ddsc,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(mavstack_recorder PUBLIC mavstack::mcap PRIVATE mavstack_idl_cyclone CycloneDDS::ddsc
                                                                        mavstack::dds mavstack::idl Threads::Threads)
target_compile_definitions(mavstack_recorder PRIVATE MAVSTACK_SOURCE_DIR="${MAVSTACK_SOURCE_DIR}")

if(MAVSTACK_BUILD_TESTS)
  add_executable(mcap_writer_test test/mcap_writer_test.cpp)
  target_link_libraries(mcap_writer_test PRIVATE mavstack::mcap PkgConfig::ZSTD PkgConfig::LZ4 GTest::gtest_main)
  gtest_discover_tests(mcap_writer_test)
endif()
