# Component base, registry, the process host (composition), the lockstep protocol and the supervisor of a
# deployment's processes.
add_library(mavstack_runtime src/registry.cpp src/process.cpp src/deployment.cpp src/lockstep.cpp src/supervisor.cpp)
add_library(mavstack::runtime ALIAS mavstack_runtime)
target_include_directories(mavstack_runtime PUBLIC include)
target_link_libraries(mavstack_runtime PUBLIC mavstack::dds mavstack::config mavstack::common)

if(MAVSTACK_BUILD_TESTS)
  # Process files, overrides and the lockstep protocol's settings and schedule, without DDS (no domain).
  add_executable(runtime_test test/process_spec_test.cpp test/lockstep_test.cpp)
  target_link_libraries(runtime_test PRIVATE mavstack::runtime mavstack::config mavstack::config_test_support GTest::gtest_main)
  gtest_discover_tests(runtime_test)
  # Child processes only (/bin/sh, /bin/sleep): no DDS.
  add_executable(supervisor_test test/supervisor_test.cpp)
  target_link_libraries(supervisor_test PRIVATE mavstack::runtime GTest::gtest_main)
  gtest_discover_tests(supervisor_test PROPERTIES TIMEOUT 60)
endif()
