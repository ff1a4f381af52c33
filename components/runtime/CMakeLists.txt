# Component base, registry, the process host (composition) and the supervisor of a deployment's processes.
add_library(mavstack_runtime src/registry.cpp src/process.cpp src/deployment.cpp src/supervisor.cpp)
add_library(mavstack::runtime ALIAS mavstack_runtime)
target_include_directories(mavstack_runtime PUBLIC include)
target_link_libraries(mavstack_runtime PUBLIC mavstack::dds mavstack::config mavstack::common)

if(MAVSTACK_BUILD_TESTS)
  # Child processes only (/bin/sh, /bin/sleep): no DDS.
  add_executable(supervisor_test test/supervisor_test.cpp)
  target_link_libraries(supervisor_test PRIVATE mavstack::runtime GTest::gtest_main)
  gtest_discover_tests(supervisor_test PROPERTIES TIMEOUT 60)
endif()
