# Rotor fault detection and isolation (issue #20): the pure core and its DDS node (rotor_fault_detector).
add_library(mavstack_fault_detection src/rotor_fdi.cpp)
add_library(mavstack::fault_detection ALIAS mavstack_fault_detection)
target_include_directories(mavstack_fault_detection PUBLIC include)
# common: SampleGate, the input checks every component applies.
target_link_libraries(mavstack_fault_detection PUBLIC Eigen3::Eigen mavstack::allocation mavstack::common)

if(MAVSTACK_BUILD_TESTS)
  # The thrust-loss cases run the real plant model (mavstack::sim) on the shipped vehicle files.
  add_executable(fault_detection_test test/rotor_fdi_test.cpp test/allocation_counter.cpp)
  target_link_libraries(fault_detection_test
    PRIVATE mavstack::fault_detection mavstack::sim mavstack::config mavstack::common GTest::gtest_main)
  gtest_discover_tests(fault_detection_test)
endif()

# DDS node (component "rotor_fault_detector").
add_library(mavstack_fault_detection_node node/fault_detection_node.cpp)
add_library(mavstack::fault_detection_node ALIAS mavstack_fault_detection_node)
target_include_directories(mavstack_fault_detection_node PUBLIC node)
target_link_libraries(mavstack_fault_detection_node
  PUBLIC mavstack::runtime mavstack::fault_detection PRIVATE mavstack::dds mavstack::idl mavstack::common)
