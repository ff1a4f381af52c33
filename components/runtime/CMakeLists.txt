# Component base, registry and the process host (composition).
add_library(mavstack_runtime src/registry.cpp src/process.cpp src/deployment.cpp src/lockstep.cpp)
add_library(mavstack::runtime ALIAS mavstack_runtime)
target_include_directories(mavstack_runtime PUBLIC include)
target_link_libraries(mavstack_runtime PUBLIC mavstack::dds mavstack::config PRIVATE mavstack::common)

if(MAVSTACK_BUILD_TESTS)
  # The lockstep protocol's settings and schedule, without DDS.
  add_executable(lockstep_test test/lockstep_test.cpp)
  target_link_libraries(lockstep_test PRIVATE mavstack::runtime mavstack::config GTest::gtest_main)
  gtest_discover_tests(lockstep_test)
endif()
