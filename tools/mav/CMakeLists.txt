# `mav`: the command line of the stack (topics, run, check, demo; launch/fly/traj/alloc come with their issues).
add_executable(mav main.cpp fly_command.cpp launch_command.cpp alloc_command.cpp traj_command.cpp record_command.cpp
                   sysid_command.cpp report_command.cpp replay_command.cpp)
target_link_libraries(mav PRIVATE mavstack::sysid mavstack::sysid_excitation mavstack_sysid_conversions mavstack::mcap mavstack_sim_conversions mavstack::sim
                          mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
                                  mavstack::vehicle mavstack::common mavstack::allocation mavstack::trajectory
                                  mavstack::trajectory_msg mavstack_trajectory_service_conversions mavstack::recorder mavstack::report_loader mavstack::replay)
set_target_properties(mav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(mav PRIVATE MAVSTACK_SOURCE_DIR="${MAVSTACK_SOURCE_DIR}")
