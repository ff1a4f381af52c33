add_library(mavstack_builtin builtin.cpp)
add_library(mavstack::builtin ALIAS mavstack_builtin)
target_include_directories(mavstack_builtin PUBLIC include)
target_link_libraries(mavstack_builtin PUBLIC mavstack::runtime
  PRIVATE mavstack::demo_nodes mavstack::position_control_node mavstack::rate_control_node mavstack::allocation_node
          mavstack::trajectory_service_node mavstack::sim_node mavstack::estimation_node mavstack::sysid_node mavstack::excitation_node
          mavstack::fault_detection_node
          mavstack_position_control_conversions mavstack_rate_control_conversions)
