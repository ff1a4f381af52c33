# Trajectories (Sec. IV): evaluation shared with the controller; the planner and the service come with
# the trajectory issue.
add_library(mavstack_trajectory src/piecewise_polynomial.cpp)
add_library(mavstack::trajectory ALIAS mavstack_trajectory)
target_include_directories(mavstack_trajectory PUBLIC include)
target_link_libraries(mavstack_trajectory PUBLIC Eigen3::Eigen)

# Message conversions, used by the trajectory service and the position controller nodes.
add_library(mavstack_trajectory_msg node/trajectory_conversions.cpp)
add_library(mavstack::trajectory_msg ALIAS mavstack_trajectory_msg)
target_include_directories(mavstack_trajectory_msg PUBLIC node)
target_link_libraries(mavstack_trajectory_msg PUBLIC mavstack::trajectory mavstack::idl)

if(MAVSTACK_BUILD_TESTS)
  add_executable(trajectory_msg_test test/trajectory_conversions_test.cpp)
  target_link_libraries(trajectory_msg_test PRIVATE mavstack::trajectory_msg GTest::gtest_main)
  gtest_discover_tests(trajectory_msg_test)
  add_executable(trajectory_test test/piecewise_polynomial_test.cpp)
  target_link_libraries(trajectory_test PRIVATE mavstack::trajectory GTest::gtest_main)
  gtest_discover_tests(trajectory_test)
endif()
