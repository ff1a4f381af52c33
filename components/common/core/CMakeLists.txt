add_library(mavstack_common src/log.cpp src/latency_stats.cpp src/clock.cpp src/scheduling.cpp src/error_stats.cpp
  src/json_writer.cpp)
add_library(mavstack::common ALIAS mavstack_common)
target_include_directories(mavstack_common PUBLIC include)
target_link_libraries(mavstack_common PUBLIC Threads::Threads Eigen3::Eigen)

if(MAVSTACK_BUILD_TESTS)
  add_executable(common_test test/common_test.cpp test/latency_histogram_test.cpp test/scheduling_test.cpp
    test/error_stats_test.cpp test/json_writer_test.cpp)
  target_link_libraries(common_test PRIVATE mavstack::common GTest::gtest_main)
  gtest_discover_tests(common_test)
endif()
