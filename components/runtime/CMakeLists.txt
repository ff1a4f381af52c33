# Component base, registry and the process host (composition).
add_library(mavstack_runtime src/registry.cpp src/process.cpp src/deployment.cpp src/lockstep.cpp)
add_library(mavstack::runtime ALIAS mavstack_runtime)
target_include_directories(mavstack_runtime PUBLIC include)
target_link_libraries(mavstack_runtime PUBLIC mavstack::dds mavstack::config PRIVATE mavstack::common)

# Process files, overrides and the lockstep protocol's settings and schedule, without DDS (no domain).
if(MAVSTACK_BUILD_TESTS)
  add_executable(runtime_test test/process_spec_test.cpp test/lockstep_test.cpp)
  target_link_libraries(runtime_test PRIVATE mavstack::runtime mavstack::config mavstack::config_test_support GTest::gtest_main)
  gtest_discover_tests(runtime_test)
endif()
