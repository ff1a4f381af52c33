# Body-rate loop (Sec. III-C): pure core + command staleness, DDS node, tests.
add_library(mavstack_rate_control
  src/rate_controller.cpp src/rate_controller_config.cpp src/command_watchdog.cpp)
add_library(mavstack::rate_control ALIAS mavstack_rate_control)
target_include_directories(mavstack_rate_control PUBLIC include)
target_link_libraries(mavstack_rate_control PUBLIC Eigen3::Eigen PRIVATE mavstack::config)

if(MAVSTACK_BUILD_TESTS)
  add_executable(rate_control_test
    test/rate_controller_test.cpp test/rate_controller_config_test.cpp test/command_watchdog_test.cpp)
  # The config test builds ConfigNodes itself and catches ConfigError, so it links config directly.
  target_link_libraries(rate_control_test PRIVATE mavstack::rate_control mavstack::config mavstack::config_test_support GTest::gtest_main)
  # paths::data_file() finds the shipped deploy/control/*.yaml files.
  target_link_libraries(rate_control_test PRIVATE mavstack::common)
  gtest_discover_tests(rate_control_test)
endif()

# DDS node (component "rate_controller") and its DDS-free conversions.
add_library(mavstack_rate_control_conversions node/rate_control_conversions.cpp)
target_include_directories(mavstack_rate_control_conversions PUBLIC node)
target_link_libraries(mavstack_rate_control_conversions
  PUBLIC mavstack::rate_control mavstack::idl PRIVATE mavstack::common)
add_library(mavstack_rate_control_node node/rate_control_node.cpp)
add_library(mavstack::rate_control_node ALIAS mavstack_rate_control_node)
target_link_libraries(mavstack_rate_control_node
  PUBLIC mavstack::runtime mavstack::rate_control PRIVATE mavstack_rate_control_conversions mavstack::dds mavstack::config)
if(MAVSTACK_BUILD_TESTS)
  add_executable(rate_control_conversions_test test/rate_control_conversions_test.cpp)
  target_link_libraries(rate_control_conversions_test PRIVATE mavstack_rate_control_conversions GTest::gtest_main)
  gtest_discover_tests(rate_control_conversions_test)
endif()
