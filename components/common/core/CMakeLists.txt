add_library(mavstack_common SHARED src/log.cpp src/latency_stats.cpp src/clock.cpp src/scheduling.cpp
  src/error_stats.cpp src/json_writer.cpp src/paths.cpp src/plugin_library.cpp src/sample_gate.cpp)
add_library(mavstack::common ALIAS mavstack_common)
target_include_directories(mavstack_common PUBLIC include)
target_link_libraries(mavstack_common PUBLIC Threads::Threads Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS})
# paths::data_dir() finds share/mavstack from the library's or the executable's folder (root CMakeLists.txt).
# Relative install-layout facts, the same in the build tree: no absolute path is compiled in.
target_compile_definitions(mavstack_common PRIVATE MAVSTACK_LIBDIR_TO_DATADIR="${MAVSTACK_LIBDIR_TO_DATADIR}"
                                                   MAVSTACK_BINDIR_TO_DATADIR="${MAVSTACK_BINDIR_TO_DATADIR}")

if(MAVSTACK_BUILD_TESTS)
  add_executable(common_test test/common_test.cpp test/latency_histogram_test.cpp test/scheduling_test.cpp
    test/error_stats_test.cpp test/json_writer_test.cpp test/paths_test.cpp test/sample_gate_test.cpp
    test/imu_spike_filter_test.cpp)
  target_link_libraries(common_test PRIVATE mavstack::common GTest::gtest_main)
  gtest_discover_tests(common_test)
endif()
