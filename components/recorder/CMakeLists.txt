# Recorder: MCAP writer (pure C++) and a Cyclone DDS participant that records the stack's topics with it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # Debian: libzstd-dev
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)    # Debian: liblz4-dev
add_library(mavstack_mcap src/mcap_writer.cpp src/mcap_reader.cpp src/mcap_compression.cpp)
add_library(mavstack::mcap ALIAS mavstack_mcap)
target_include_directories(mavstack_mcap PUBLIC include)
target_link_libraries(mavstack_mcap PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)

# Foxglove's 3-D panel schemas (idl/foxglove/) and the flight scene derived from recorded quantities: pure
# C++/Eigen (the schema texts are compiled in).
set(foxglove_idl_dirs ${PROJECT_SOURCE_DIR}/idl/foxglove ${PROJECT_SOURCE_DIR}/idl/scene)
set(foxglove_idl_cpp ${CMAKE_CURRENT_BINARY_DIR}/gen/foxglove_idl.cpp)
file(GLOB foxglove_idl_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/foxglove/*.idl ${PROJECT_SOURCE_DIR}/idl/scene/*.idl)
add_custom_command(
  OUTPUT ${foxglove_idl_cpp}
  COMMAND ${CMAKE_COMMAND} "-DIDL_DIRS=${foxglove_idl_dirs}" -DOUT=${foxglove_idl_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_foxglove_idl.cmake
  DEPENDS ${foxglove_idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_foxglove_idl.cmake
  COMMENT "embedding idl/foxglove"
  VERBATIM)
add_library(mavstack_foxglove_scene src/foxglove_messages.cpp src/flight_scene.cpp ${foxglove_idl_cpp})
add_library(mavstack::foxglove_scene ALIAS mavstack_foxglove_scene)
target_include_directories(mavstack_foxglove_scene PUBLIC include PRIVATE src)
target_link_libraries(mavstack_foxglove_scene PUBLIC Eigen3::Eigen mavstack::trajectory)

# Recorded samples (CDR) -> the derived channels' messages: DDS-free, decodes with the generated types.
add_library(mavstack_scene_channels src/scene_channels.cpp)
add_library(mavstack::scene_channels ALIAS mavstack_scene_channels)
target_include_directories(mavstack_scene_channels PUBLIC include)
target_link_libraries(mavstack_scene_channels PUBLIC mavstack::foxglove_scene
                                              PRIVATE mavstack::idl mavstack::trajectory_msg mavstack::common)

find_package(CycloneDDS REQUIRED)
if(NOT TARGET mavstack_idl_cyclone)
  message(FATAL_ERROR "the recorder needs Cyclone DDS and idlc (cyclonedds-dev)")
endif()
# Table of the idlc descriptors, regenerated whenever the IDL changes.
set(cyclone_gen ${CMAKE_BINARY_DIR}/idl/gen_cyclone)
set(descriptors ${CMAKE_CURRENT_BINARY_DIR}/gen/cyclone_descriptors.c)
file(GLOB idl_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/mavstack/msg/*.idl)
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
target_link_libraries(mavstack_recorder PUBLIC mavstack::mcap mavstack::scene_channels
                                        PRIVATE mavstack_idl_cyclone CycloneDDS::ddsc mavstack::dds mavstack::idl
                                                mavstack::common Threads::Threads)

if(MAVSTACK_BUILD_TESTS)
  add_executable(mcap_writer_test test/mcap_writer_test.cpp)
  target_link_libraries(mcap_writer_test PRIVATE mavstack::mcap PkgConfig::ZSTD PkgConfig::LZ4 GTest::gtest_main)
  gtest_discover_tests(mcap_writer_test TEST_PREFIX "mcap.")
  add_executable(mcap_reader_test test/mcap_reader_test.cpp)
  target_link_libraries(mcap_reader_test PRIVATE mavstack::mcap PkgConfig::ZSTD GTest::gtest_main)
  gtest_discover_tests(mcap_reader_test TEST_PREFIX "mcap.")
  add_executable(foxglove_scene_test test/flight_scene_test.cpp test/scene_channels_test.cpp)
  target_link_libraries(foxglove_scene_test PRIVATE mavstack::scene_channels mavstack::foxglove_scene mavstack::idl
                                                    mavstack::trajectory_msg GTest::gtest_main)
  gtest_discover_tests(foxglove_scene_test TEST_PREFIX "foxglove.")
endif()
