# Plant simulator (issue 4): pure core here; the DDS node comes with the lead's node work.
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
  # Where the shipped deploy/ files are.
  target_compile_definitions(sim_test PRIVATE MAVSTACK_SOURCE_DIR="${MAVSTACK_SOURCE_DIR}")
  gtest_discover_tests(sim_test)
endif()

if(MAVSTACK_BUILD_BENCHMARKS)
  add_executable(plant_bench bench/plant_bench.cpp)
  target_link_libraries(plant_bench PRIVATE mavstack::sim benchmark::benchmark)
  target_compile_definitions(plant_bench PRIVATE MAVSTACK_SOURCE_DIR="${MAVSTACK_SOURCE_DIR}")
endif()
