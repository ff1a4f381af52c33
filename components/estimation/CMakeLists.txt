# State estimation (Sec. II-A): error-state EKF core (pose + IMU, delayed poses), DDS node, tests, benchmark.

add_library(mavstack_estimation src/ekf.cpp src/ekf_config.cpp)
add_library(mavstack::estimation ALIAS mavstack_estimation)
target_include_directories(mavstack_estimation PUBLIC include)
target_link_libraries(mavstack_estimation PUBLIC Eigen3::Eigen mavstack::common PRIVATE mavstack::config)

if(MAVSTACK_BUILD_TESTS)
  add_executable(estimation_test
    test/ekf_test.cpp test/ekf_monte_carlo_test.cpp test/ekf_config_test.cpp)
  target_include_directories(estimation_test PRIVATE test ${MAVSTACK_SOURCE_DIR}/sim/test)
  # The plant core generates the data; the config test builds ConfigNodes itself.
  target_link_libraries(estimation_test
    PRIVATE mavstack::estimation mavstack::sim mavstack::config mavstack::config_test_support GTest::gtest_main)
  target_link_libraries(estimation_test PRIVATE mavstack::common)  # paths::data_file(): deploy/estimation
  gtest_discover_tests(estimation_test DISCOVERY_TIMEOUT 30)
endif()

if(MAVSTACK_BUILD_BENCHMARKS)
  add_executable(ekf_bench bench/ekf_bench.cpp)
  target_link_libraries(ekf_bench PRIVATE mavstack::estimation benchmark::benchmark)
endif()

# DDS node (component "estimator") and its DDS-free conversions.
add_library(mavstack_estimation_conversions node/estimation_conversions.cpp)
target_include_directories(mavstack_estimation_conversions PUBLIC node)
target_link_libraries(mavstack_estimation_conversions PUBLIC mavstack::estimation mavstack::idl PRIVATE mavstack::common)
add_library(mavstack_estimation_node node/estimation_node.cpp)
add_library(mavstack::estimation_node ALIAS mavstack_estimation_node)
target_include_directories(mavstack_estimation_node PUBLIC node)
target_link_libraries(mavstack_estimation_node
  PUBLIC mavstack::runtime mavstack::estimation PRIVATE mavstack_estimation_conversions mavstack::dds mavstack::common)
if(MAVSTACK_BUILD_TESTS)
  add_executable(estimation_conversions_test test/estimation_conversions_test.cpp)
  target_link_libraries(estimation_conversions_test PRIVATE mavstack_estimation_conversions GTest::gtest_main)
  gtest_discover_tests(estimation_conversions_test)
endif()
