# `mav`: the command line of the stack (topics, run, check, demo; launch/fly/traj/alloc come with their issues).
add_executable(mav main.cpp fly_command.cpp launch_command.cpp alloc_command.cpp traj_command.cpp record_command.cpp
                   sysid_command.cpp report_command.cpp replay_command.cpp)
target_link_libraries(mav PRIVATE mavstack::sysid mavstack::sysid_excitation mavstack_sysid_conversions mavstack::mcap mavstack_sim_conversions mavstack::sim
                          mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
                                  mavstack::vehicle mavstack::common mavstack::allocation mavstack::trajectory
                                  mavstack::trajectory_msg mavstack_trajectory_service_conversions mavstack::recorder mavstack::report_loader mavstack::replay)
# The install layout (bin/ beside lib/ and share/mavstack): mav finds its data as it would installed.
set_target_properties(mav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${MAVSTACK_BUILD_BINDIR})
