# Trajectories (Sec. IV): evaluation shared with the controller, the minimum-derivative planner, time
# allocation and the request validator/facade of the trajectory service (its DDS node is separate).
add_library(mavstack_trajectory
  src/piecewise_polynomial.cpp src/polynomial_planner.cpp src/segment_extrema.cpp src/time_allocation.cpp
  src/trajectory_request.cpp src/trajectory_request_config.cpp)
add_library(mavstack::trajectory ALIAS mavstack_trajectory)
target_include_directories(mavstack_trajectory PUBLIC include)
target_link_libraries(mavstack_trajectory PUBLIC Eigen3::Eigen PRIVATE mavstack::config)

if(MAVSTACK_BUILD_TESTS)
  add_executable(trajectory_test
    test/piecewise_polynomial_test.cpp test/polynomial_planner_test.cpp test/segment_extrema_test.cpp
    test/time_allocation_test.cpp test/trajectory_request_test.cpp test/trajectory_request_config_test.cpp)
  target_link_libraries(trajectory_test PRIVATE mavstack::trajectory mavstack::config GTest::gtest_main)
  target_link_libraries(trajectory_test PRIVATE mavstack::common)  # paths::data_file(): deploy/trajectories
  gtest_discover_tests(trajectory_test PROPERTIES TIMEOUT 300)

  # `mav traj plan --json` parsed back: coefficients hit the waypoints, joints are continuous up to snap,
  # the printed cost equals a numeric integral; every shipped request under deploy/trajectories/ plans.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    file(GLOB traj_requests CONFIGURE_DEPENDS ${MAVSTACK_SOURCE_DIR}/deploy/trajectories/*.yaml)
    foreach(request ${traj_requests})
      get_filename_component(name ${request} NAME_WE)
      add_test(NAME mav_traj_json.${name}
        COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/check_traj_json.py $<TARGET_FILE:mav> ${request})
    endforeach()
    add_test(NAME mav_traj_rejects_low_degree
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/check_traj_json.py --expect-reject
              $<TARGET_FILE:mav> ${CMAKE_CURRENT_SOURCE_DIR}/test/data/low_degree.yaml
              "low_degree.yaml:4:9: degree: 8 is below the minimum 9 for 2 waypoints")
  endif()
endif()

if(MAVSTACK_BUILD_BENCHMARKS)
  add_executable(trajectory_bench bench/trajectory_bench.cpp)
  target_link_libraries(trajectory_bench PRIVATE mavstack::trajectory benchmark::benchmark)
endif()

# Message conversions (msg::Trajectory <-> PiecewisePolynomial), used by the trajectory service and the
# position controller nodes.
add_library(mavstack_trajectory_msg node/trajectory_conversions.cpp)
add_library(mavstack::trajectory_msg ALIAS mavstack_trajectory_msg)
target_include_directories(mavstack_trajectory_msg PUBLIC node)
target_link_libraries(mavstack_trajectory_msg PUBLIC mavstack::trajectory mavstack::idl)
if(MAVSTACK_BUILD_TESTS)
  add_executable(trajectory_msg_test test/trajectory_conversions_test.cpp)
  target_link_libraries(trajectory_msg_test PRIVATE mavstack::trajectory_msg GTest::gtest_main)
  gtest_discover_tests(trajectory_msg_test)
endif()

# Trajectory service DDS node (component "trajectory_service") and its DDS-free conversions.
add_library(mavstack_trajectory_service_conversions node/trajectory_service_conversions.cpp)
target_include_directories(mavstack_trajectory_service_conversions PUBLIC node)
target_link_libraries(mavstack_trajectory_service_conversions
  PUBLIC mavstack::trajectory mavstack::idl mavstack::common)
add_library(mavstack_trajectory_service_node node/trajectory_service_node.cpp)
add_library(mavstack::trajectory_service_node ALIAS mavstack_trajectory_service_node)
target_include_directories(mavstack_trajectory_service_node PUBLIC node)
target_link_libraries(mavstack_trajectory_service_node
  PUBLIC mavstack::runtime mavstack::trajectory
  PRIVATE mavstack_trajectory_service_conversions mavstack::trajectory_msg mavstack::dds mavstack::common)
if(MAVSTACK_BUILD_TESTS)
  add_executable(trajectory_service_conversions_test test/trajectory_service_conversions_test.cpp)
  target_link_libraries(trajectory_service_conversions_test PRIVATE mavstack_trajectory_service_conversions GTest::gtest_main)
  gtest_discover_tests(trajectory_service_conversions_test)
endif()
