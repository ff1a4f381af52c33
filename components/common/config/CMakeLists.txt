# components/common/config/CMakeLists.txt
add_library(mavstack_config SHARED src/config_node.cpp)
add_library(mavstack::config ALIAS mavstack_config)
target_include_directories(mavstack_config PUBLIC include)
# yaml-cpp is public: ConfigNode holds a YAML::Node. Eigen is only used by the .cpp.
target_link_libraries(mavstack_config PUBLIC yaml-cpp PRIVATE Eigen3::Eigen)

if(MAVSTACK_BUILD_TESTS)
  add_executable(config_test test/config_node_test.cpp)
  target_link_libraries(config_test
    PRIVATE mavstack::config Eigen3::Eigen GTest::gmock GTest::gtest_main)
  gtest_discover_tests(config_test)
endif()

# Header-only helpers for config loader tests elsewhere.
add_library(mavstack_config_test_support INTERFACE)
add_library(mavstack::config_test_support ALIAS mavstack_config_test_support)
target_include_directories(mavstack_config_test_support INTERFACE test_support)
target_link_libraries(mavstack_config_test_support INTERFACE mavstack::config)
