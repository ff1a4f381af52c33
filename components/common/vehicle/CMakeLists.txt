# components/common/vehicle/CMakeLists.txt
add_library(mavstack_vehicle SHARED src/vehicle_description.cpp)
add_library(mavstack::vehicle ALIAS mavstack_vehicle)
target_include_directories(mavstack_vehicle
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(mavstack_vehicle PUBLIC Eigen3::Eigen PRIVATE mavstack::config)

if(MAVSTACK_BUILD_TESTS)
  add_executable(vehicle_test test/vehicle_description_test.cpp)
  # The test builds ConfigNodes itself and catches ConfigError, so it links config directly.
  target_link_libraries(vehicle_test PRIVATE mavstack::vehicle mavstack::config GTest::gtest_main)
  # paths::data_file() finds the shipped deploy/vehicles/*.yaml files.
  target_link_libraries(vehicle_test PRIVATE mavstack::common)
  gtest_discover_tests(vehicle_test)
endif()
