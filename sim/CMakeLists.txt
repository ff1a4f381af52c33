# Plant simulator (integrated at 1 kHz or faster): pure core, DDS node (lockstep / real time), tests, benchmarks.
add_library(mavstack_sim
  src/plant.cpp src/plant_model.cpp src/sim_config.cpp src/dryden_gusts.cpp src/sensor_models.cpp)
add_library(mavstack::sim ALIAS mavstack_sim)
target_include_directories(mavstack_sim PUBLIC include)
# vehicle is public: make_plant_model takes a VehicleDescription.
target_link_libraries(mavstack_sim PUBLIC Eigen3::Eigen mavstack::vehicle PRIVATE mavstack::config)

if(MAVSTACK_BUILD_TESTS)
  add_executable(sim_test
    test/rigid_body_test.cpp test/plant_physics_test.cpp test/plant_sensors_test.cpp
    test/plant_faults_test.cpp test/closed_loop_test.cpp test/dryden_gusts_test.cpp
    test/sim_config_test.cpp)
  target_link_libraries(sim_test PRIVATE mavstack::sim mavstack::config GTest::gtest_main)
  # paths::data_file() finds the shipped deploy/ files.
  target_link_libraries(sim_test PRIVATE mavstack::common)
  gtest_discover_tests(sim_test)
endif()

if(MAVSTACK_BUILD_BENCHMARKS)
  add_executable(plant_bench bench/plant_bench.cpp)
  target_link_libraries(plant_bench PRIVATE mavstack::sim mavstack::common benchmark::benchmark)
endif()

# DDS node (component "plant") and its DDS-free conversions.
add_library(mavstack_sim_conversions node/plant_conversions.cpp)
target_include_directories(mavstack_sim_conversions PUBLIC node)
target_link_libraries(mavstack_sim_conversions PUBLIC mavstack::sim mavstack::allocation mavstack::idl PRIVATE mavstack::common)
add_library(mavstack_sim_node node/plant_node.cpp node/truth_state_node.cpp)
add_library(mavstack::sim_node ALIAS mavstack_sim_node)
target_include_directories(mavstack_sim_node PUBLIC node)
target_link_libraries(mavstack_sim_node
  PUBLIC mavstack::runtime mavstack::sim mavstack::allocation
  PRIVATE mavstack_sim_conversions mavstack::dds mavstack::config mavstack::common)
if(MAVSTACK_BUILD_TESTS)
  add_executable(plant_conversions_test test/plant_conversions_test.cpp)
  target_link_libraries(plant_conversions_test PRIVATE mavstack_sim_conversions mavstack::config mavstack::common
                                               GTest::gtest_main)
  gtest_discover_tests(plant_conversions_test)
endif()
if(MAVSTACK_BUILD_BENCHMARKS)
  add_executable(lockstep_bench bench/lockstep_bench.cpp)
  target_link_libraries(lockstep_bench PRIVATE mavstack::dds mavstack::common)
  target_compile_definitions(lockstep_bench PRIVATE MAVSTACK_MAV="$<TARGET_FILE:mav>")
  add_dependencies(lockstep_bench mav)
endif()
