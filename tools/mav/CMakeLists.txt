# `mav`: the command line of the stack. Each command is argument handling, wiring and printing; the logic
# lives in the component libraries.
# The command line's own pieces (argument parser, output texts), shared with its unit test.
add_library(mavstack_mav_cli STATIC cli_args.cpp fly_output.cpp)
target_include_directories(mavstack_mav_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mavstack_mav_cli PUBLIC mavstack::scenario mavstack::common)

add_executable(mav main.cpp fly_command.cpp launch_command.cpp alloc_command.cpp traj_command.cpp record_command.cpp
                   sysid_command.cpp report_command.cpp replay_command.cpp)
target_link_libraries(mav PRIVATE mavstack_mav_cli mavstack::scenario
                          mavstack::sysid mavstack::sysid_recording mavstack::sysid_excitation mavstack::mcap mavstack_sim_conversions mavstack::sim
                          mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
                                  mavstack::vehicle mavstack::common mavstack::allocation mavstack::trajectory
                                  mavstack::trajectory_msg mavstack_trajectory_service_conversions mavstack::recorder mavstack::report_loader mavstack::replay)
# The install layout (bin/ beside lib/ and share/mavstack): mav finds its data as it would installed.
set_target_properties(mav PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${MAVSTACK_BUILD_BINDIR})

if(MAVSTACK_BUILD_TESTS)
  add_executable(mav_cli_test test/cli_args_test.cpp test/fly_output_test.cpp)
  target_link_libraries(mav_cli_test PRIVATE mavstack_mav_cli GTest::gtest_main)
  gtest_discover_tests(mav_cli_test TEST_PREFIX "cli.")
endif()
