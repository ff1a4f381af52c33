# Trajectories (Sec. IV): evaluation shared with the controller; the planner and the service come with
# the trajectory issue.
add_library(mavstack_trajectory src/piecewise_polynomial.cpp)
add_library(mavstack::trajectory ALIAS mavstack_trajectory)
target_include_directories(mavstack_trajectory PUBLIC include)
target_link_libraries(mavstack_trajectory PUBLIC Eigen3::Eigen)

if(MAVSTACK_BUILD_TESTS)
  add_executable(trajectory_test test/piecewise_polynomial_test.cpp)
  target_link_libraries(trajectory_test PRIVATE mavstack::trajectory GTest::gtest_main)
  gtest_discover_tests(trajectory_test)
endif()
