# Inversion-based outer loop (Sec. III-B): pure core, DDS node, tests, benchmark.
add_library(mavstack_position_control
  src/inversion_controller.cpp src/inversion_controller_config.cpp src/pole_placement.cpp)
add_library(mavstack::position_control ALIAS mavstack_position_control)
target_include_directories(mavstack_position_control PUBLIC include)
# The trajectory is public: update() takes a PiecewisePolynomial.
target_link_libraries(mavstack_position_control
  PUBLIC Eigen3::Eigen mavstack::trajectory PRIVATE mavstack::config)

if(MAVSTACK_BUILD_TESTS)
  add_executable(position_control_test
    test/inversion_controller_test.cpp test/inversion_controller_config_test.cpp test/pole_placement_test.cpp)
  target_link_libraries(position_control_test
    PRIVATE mavstack::position_control mavstack::config mavstack::config_test_support GTest::gtest_main)
  # paths::data_file() finds the shipped deploy/control/*.yaml files.
  target_link_libraries(position_control_test PRIVATE mavstack::common)
  gtest_discover_tests(position_control_test)
endif()

if(MAVSTACK_BUILD_BENCHMARKS)
  add_executable(control_tick_bench bench/control_tick_bench.cpp)
  target_link_libraries(control_tick_bench
    PRIVATE mavstack::position_control mavstack::rate_control mavstack::allocation mavstack::common benchmark::benchmark)
endif()

# DDS node (component "position_controller") and its DDS-free conversions.
add_library(mavstack_position_control_conversions node/position_control_conversions.cpp)
target_include_directories(mavstack_position_control_conversions PUBLIC node)
target_link_libraries(mavstack_position_control_conversions
  PUBLIC mavstack::position_control mavstack::idl PRIVATE mavstack::common)
add_library(mavstack_position_control_node node/position_control_node.cpp)
add_library(mavstack::position_control_node ALIAS mavstack_position_control_node)
target_link_libraries(mavstack_position_control_node
  PUBLIC mavstack::runtime PRIVATE mavstack_position_control_conversions mavstack::trajectory_msg mavstack::dds
  mavstack::common)
if(MAVSTACK_BUILD_TESTS)
  add_executable(position_control_conversions_test test/position_control_conversions_test.cpp)
  target_link_libraries(position_control_conversions_test PRIVATE mavstack_position_control_conversions GTest::gtest_main)
  gtest_discover_tests(position_control_conversions_test)
endif()
