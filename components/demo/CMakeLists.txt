# Demo components: a 1 kHz source and a latency monitor (the main job until the flight exists).
add_library(mavstack_demo src/stream_monitor.cpp src/imu_signal.cpp)
add_library(mavstack::demo ALIAS mavstack_demo)
target_include_directories(mavstack_demo PUBLIC include)
target_link_libraries(mavstack_demo PUBLIC Eigen3::Eigen mavstack::common)

add_library(mavstack_demo_nodes node/demo_nodes.cpp)
add_library(mavstack::demo_nodes ALIAS mavstack_demo_nodes)
target_include_directories(mavstack_demo_nodes PUBLIC node)
target_link_libraries(mavstack_demo_nodes PUBLIC mavstack::runtime PRIVATE mavstack::demo mavstack::dds mavstack::config)

if(MAVSTACK_BUILD_TESTS)
  add_executable(demo_test test/stream_monitor_test.cpp)
  target_link_libraries(demo_test PRIVATE mavstack::demo GTest::gtest_main)
  gtest_discover_tests(demo_test)
endif()
