# Scenarios of `mav fly` (pure core): the scenario file, the phase schedule in simulated time, the tracking
# error per phase and the overrides a scenario lays over its deployment. The DDS side stays in tools/mav.
add_library(mavstack_scenario src/scenario.cpp src/phase_schedule.cpp src/flight_metrics.cpp
                              src/scenario_overrides.cpp)
add_library(mavstack::scenario ALIAS mavstack_scenario)
target_include_directories(mavstack_scenario PUBLIC include)
target_link_libraries(mavstack_scenario PUBLIC Eigen3::Eigen mavstack::common mavstack::trajectory
                                        PRIVATE mavstack::config mavstack::runtime mavstack::sim mavstack::vehicle)

if(MAVSTACK_BUILD_TESTS)
  add_executable(scenario_test test/scenario_test.cpp test/phase_schedule_test.cpp test/flight_metrics_test.cpp
                               test/scenario_overrides_test.cpp)
  target_link_libraries(scenario_test PRIVATE mavstack::scenario mavstack::config mavstack::config_test_support
                                              GTest::gtest_main)
  target_compile_definitions(scenario_test PRIVATE MAVSTACK_SOURCE_DIR="${MAVSTACK_SOURCE_DIR}")
  gtest_discover_tests(scenario_test)
endif()
