# Cross-component tests: DDS between participants and processes, config errors through the CLI, network
# confinement in namespaces. Every DDS test has its own domain id (ctest -j2 runs them side by side).
add_executable(dds_runtime_test dds/dds_runtime_test.cpp)
target_link_libraries(dds_runtime_test PRIVATE mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
                                               mavstack::common mavstack_test_support GTest::gtest_main)
gtest_discover_tests(dds_runtime_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 120)

# Config errors: `mav` names file, line, column, key path and reason, exits 2, starts nothing.
set(plant_process_file ${MAVSTACK_SOURCE_DIR}/deploy/processes/stack/plant.yaml)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/config/bad)
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
set(mav $<TARGET_FILE:mav>)
function(config_error_test name cmd file expected)
  add_test(NAME config_error.${name} COMMAND ${expect} 2 "${bad}/${file}:${expected}" -- ${mav} ${cmd} ${bad}/${file})
endfunction()
config_error_test(unknown_component_type run unknown_component_type.yaml
  "5:11: components[0].type: unknown component type 'demo_sourse' (known: demo_source, latency_monitor, ...")
config_error_test(unknown_key run unknown_key.yaml
  "3:3: process: unknown key 'duraton_s' (known: name, domain_id, participant_profile, qos_file, duration_s, status_period_s, realtime_priority, cpus, clock, lockstep, plugins)")
config_error_test(cpus run cpus.yaml "3:9: process.cpus: CPU -1 is not a CPU number")
config_error_test(realtime_priority run realtime_priority.yaml
  "3:22: process.realtime_priority: must be in 0..99 (0: normal scheduling, 1..99: SCHED_FIFO priority)")
config_error_test(nan run nan_rate.yaml "7:16: components[0].config.rate_hz: expected a finite number, got .nan")
config_error_test(wrong_type run wrong_type.yaml "3:14: process.domain_id: expected an integer, got 'seven'")
config_error_test(missing_key run missing_name.yaml "2:3: process: missing required key 'name'")
config_error_test(unknown_topic run unknown_topic.yaml
  "7:14: components[0].config.topic: unknown topic 'imu_raw' (known: imu, pose, rotor_speeds, ...")
config_error_test(duplicate_component run duplicate_component.yaml
  "6:11: components[1].name: component name 'a' is used twice")
config_error_test(syntax_error run syntax_error.yaml "4:1: invalid YAML: end of sequence flow not found")
config_error_test(negative_mass check negative_mass.yaml "2:7: mass: must be in [0.01, 1000] kg, got -1.5")
# Absurd but finite: a plausibility range, not NaN rotor speeds from `mav alloc`.
add_test(NAME config_error.absurd_speed_max
  COMMAND ${expect} 2 "${bad}/absurd_speed_max.yaml:9:14: rotor.speed_max: must be in [0, 10000] rad/s, got 1e+300"
          -- ${mav} alloc ${bad}/absurd_speed_max.yaml --accel 0 0 0 --thrust 9.81)
# Hostile YAML is an error at a position, not a crash or a hang: an alias inside the map it names,
# aliases expanding to 9^9 nodes, nesting one level deeper than allowed.
config_error_test(recursive_alias check recursive_alias.yaml
  "7:3: rotor.again: recursive alias (refers to a map or sequence containing it)")
config_error_test(billion_laughs check billion_laughs.yaml
  "3:8: g[0][4][8][3][1][7][0]: more than 1000000 nodes with aliases expanded")
string(REPEAT "[0]" 63 deep_path)
config_error_test(deep_nesting check deep_nesting.yaml "3:70: mass${deep_path}: nesting deeper than 64 levels")
# A component's config laid over its config_file: errors in either name the file they are in.
config_error_test(config_overlay_value run estimator_overlay.yaml "7:30: ordered_inputs: expected true or false, got 'maybe'")
config_error_test(config_overlay_key run estimator_overlay_key.yaml
  "7:25: unknown key 'gate_chi3' (known: gravity, imu, pose, init, calibration, buffer_duration, imu_rate_hz, max_imu_gap, future_tolerance, gate_chi2, max_consecutive_rejections, pose_timeout, ordered_inputs)")
# Component plugins: a library that does not load, one that lacks the entry point (found through
# MAVSTACK_PLUGIN_PATH), both at their entry of process.plugins.
config_error_test(missing_plugin run missing_plugin.yaml
  "3:13: process.plugins[0]: cannot load component library '${bad}/libno_such_component.so': ...")
add_test(NAME config_error.plugin_without_entry_point
  COMMAND ${expect} 2 "${bad}/plugin_without_entry_point.yaml:3:13: process.plugins[0]: component library '$<TARGET_FILE:runtime_test_no_entry_point_plugin>' does not export mavstack_register_components: ..."
          -- ${mav} run ${bad}/plugin_without_entry_point.yaml)
set_tests_properties(config_error.plugin_without_entry_point PROPERTIES
  ENVIRONMENT MAVSTACK_PLUGIN_PATH=$<TARGET_FILE_DIR:runtime_test_no_entry_point_plugin>)
add_test(NAME config_error.missing_file
  COMMAND ${expect} 2 "${bad}/no_such_file.yaml: cannot open file: No such file or directory" -- ${mav} run ${bad}/no_such_file.yaml)

# Every shipped file under deploy/ loads and validates.
file(GLOB_RECURSE deploy_yaml CONFIGURE_DEPENDS ${MAVSTACK_SOURCE_DIR}/deploy/processes/*.yaml
     ${MAVSTACK_SOURCE_DIR}/deploy/vehicles/*.yaml ${MAVSTACK_SOURCE_DIR}/deploy/deployments/*.yaml)
add_test(NAME deploy_files_validate COMMAND ${mav} check ${deploy_yaml})
# Every shipped scenario (and the test scenarios) loads with its trajectories, deployment and overrides.
file(GLOB scenario_yaml CONFIGURE_DEPENDS ${MAVSTACK_SOURCE_DIR}/deploy/scenarios/*.yaml
     ${CMAKE_CURRENT_SOURCE_DIR}/flight/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/report/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/replay/short.yaml)
# excitation.yaml is the identification excitation (mav sysid, the excitation component), not a flight.
list(REMOVE_ITEM scenario_yaml ${MAVSTACK_SOURCE_DIR}/deploy/scenarios/excitation.yaml)
foreach(f ${scenario_yaml})
  get_filename_component(n ${f} NAME_WE)
  get_filename_component(d ${f} DIRECTORY)
  get_filename_component(d ${d} NAME)
  add_test(NAME scenario_validates.${d}.${n} COMMAND ${mav} fly ${f} --check)
endforeach()

# The README's main job, briefly: two processes, messages flow (the monitor must see samples).
add_test(NAME mav_demo_two_processes COMMAND ${mav} demo --domain 71)
set_tests_properties(mav_demo_two_processes PROPERTIES TIMEOUT 90
  PASS_REGULAR_EXPRESSION "total imu: [0-9.]+ Hz, [1-9][0-9]+ received")
# Every --json output of mav is JSON (one writer, strings escaped): parsed back by Python's json module.
if(Python3_FOUND)
  set(json_parses ${Python3_EXECUTABLE} -c "import json, subprocess, sys; json.loads(subprocess.run(sys.argv[1:], check=True, capture_output=True, text=True).stdout)")
  add_test(NAME cli.json_parses.topics COMMAND ${json_parses} ${mav} topics --json)
  add_test(NAME cli.json_parses.alloc
    COMMAND ${json_parses} ${mav} alloc ${MAVSTACK_SOURCE_DIR}/deploy/vehicles/firefly.yaml --accel 100 -200 30 --thrust 20 --failed 1,4 --json)
  add_test(NAME cli.json_parses.traj COMMAND ${json_parses} ${mav} traj plan ${MAVSTACK_SOURCE_DIR}/deploy/trajectories/takeoff.yaml --json)
endif()
# One argument parser: bad usage and bad values exit 2 in every command, naming the option.
function(cli_usage_test name expected)
  add_test(NAME cli.usage.${name} COMMAND ${expect} 2 "${expected}" -- ${mav} ${ARGN})
endfunction()
cli_usage_test(fly_bad_domain "mav fly: --domain: expected 0..232, got 'x'"
  fly ${CMAKE_CURRENT_SOURCE_DIR}/flight/short_lockstep.yaml --domain x)
cli_usage_test(launch_bad_domain "mav launch: --domain: expected 0..232, got '300'"
  launch ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_multi_process.yaml --domain 300)
cli_usage_test(run_bad_domain "mav run: --domain: expected 0..232, got '-1'" run ${plant_process_file} --domain -1)
cli_usage_test(record_bad_count "mav record: --count: expected an integer >= 0, got '1.5'" record x.mcap --count 1.5)
cli_usage_test(alloc_unknown_option "mav alloc: unknown option '--thrusts'"
  alloc ${MAVSTACK_SOURCE_DIR}/deploy/vehicles/firefly.yaml --accel 0 0 0 --thrusts 9.81)
cli_usage_test(alloc_missing_values "mav alloc: --accel needs 3 numbers"
  alloc ${MAVSTACK_SOURCE_DIR}/deploy/vehicles/firefly.yaml --accel 0 0)
cli_usage_test(sysid_missing_value "mav sysid: --csv needs a value" sysid x.mcap --vehicle v.yaml --csv)
cli_usage_test(traj_usage "usage: mav traj plan REQUEST.yaml [--json]" traj plan)
cli_usage_test(report_usage "usage: mav report FILE.mcap [--json] [--out DIR] [--vehicle VEHICLE.yaml]" report a.mcap --bogus)
cli_usage_test(topics_usage "usage: mav <command> [args]" topics --jsn)
add_test(NAME mav_topics_lists_every_topic COMMAND ${mav} topics)
set_tests_properties(mav_topics_lists_every_topic PROPERTIES
  PASS_REGULAR_EXPRESSION "trajectory +mavstack/trajectory +mavstack::msg::Trajectory .*TRANSIENT_LOCAL")

# Network confinement in namespaces of its own (needs root, as CI has): nothing leaves loopback by default.
add_test(NAME network_confinement COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/net/network_confinement.sh ${mav} 73)
set_tests_properties(network_confinement PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)


# Every topic type across two processes with its QoS (echo_peer is the second process); a reader whose
# listener runs one real-time priority below the process, fed by echo_peer.
add_library(mavstack_test_support support/sample_fill.cpp)
target_include_directories(mavstack_test_support PUBLIC support)
target_link_libraries(mavstack_test_support PUBLIC mavstack::idl)
add_executable(echo_peer dds/echo_peer.cpp)
target_link_libraries(echo_peer PRIVATE mavstack::dds)
target_include_directories(echo_peer PRIVATE support)
add_executable(roundtrip_test dds/roundtrip_test.cpp)
target_link_libraries(roundtrip_test PRIVATE mavstack::dds mavstack_test_support GTest::gtest_main)
target_compile_definitions(roundtrip_test PRIVATE MAVSTACK_ECHO_PEER="$<TARGET_FILE:echo_peer>")
add_dependencies(roundtrip_test echo_peer)
gtest_discover_tests(roundtrip_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 180)

# Foxglove reads our IDL and CDR (node + @foxglove/omgidl-*).
add_subdirectory(foxglove)
add_subdirectory(plugins)

# Control nodes over DDS answer exactly what their cores compute.
add_executable(control_nodes_test control/control_nodes_test.cpp)
target_link_libraries(control_nodes_test PRIVATE mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
  mavstack::position_control mavstack::rate_control mavstack::allocation mavstack::trajectory_msg mavstack::common
  GTest::gtest_main)
gtest_discover_tests(control_nodes_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 120)

# Lockstep without an outer loop: the rate loop's fallback answers the plant's final call, for retries 0..3.
add_executable(lockstep_fallback_test control/lockstep_fallback_test.cpp)
target_link_libraries(lockstep_fallback_test PRIVATE mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
  mavstack::rate_control mavstack::common GTest::gtest_main)
target_include_directories(lockstep_fallback_test PRIVATE support)
gtest_discover_tests(lockstep_fallback_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 120)

# The trajectory service over DDS: accepted requests published as planned, bad ones rejected with a reason.
add_executable(trajectory_service_test trajectory/trajectory_service_test.cpp)
target_link_libraries(trajectory_service_test PRIVATE mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
  mavstack::trajectory mavstack::trajectory_msg mavstack_trajectory_service_conversions GTest::gtest_main)
gtest_discover_tests(trajectory_service_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 120)

# The plant node: lockstep over DDS equals the core bit for bit; timeouts re-requested and counted.
add_executable(plant_node_test sim/plant_node_test.cpp)
target_link_libraries(plant_node_test PRIVATE mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
  mavstack::sim mavstack_sim_conversions mavstack::allocation mavstack::common GTest::gtest_main)
gtest_discover_tests(plant_node_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 120)

# mav launch: deployment start order, failures named, restart, signals, --host, config errors.
add_test(NAME mav_launch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launch/launch_test.sh ${mav})
set_tests_properties(mav_launch PROPERTIES TIMEOUT 240)

# The control stack flies the paper's experiments on perfect state (lockstep, composed): bounds from the
# paper's results, tighter since estimation is out of the loop.
add_test(NAME fly_truth_paper_phases
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_fly.py ${mav}
          ${MAVSTACK_SOURCE_DIR}/deploy/scenarios/truth_hover.yaml 91
          takeoff=0.01:0.03 hover=0.01:0.02 diagonal=0.02:0.04 square=0.02:0.04 fast=0.03:0.061 land=0.02:0.04)
set_tests_properties(fly_truth_paper_phases PROPERTIES TIMEOUT 600)
add_test(NAME fly_truth_paper_phases_multi_process
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_fly.py ${mav}
          ${MAVSTACK_SOURCE_DIR}/deploy/scenarios/truth_hover.yaml 93
          --deploy ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_truth_multi_process.yaml
          takeoff=0.01:0.03 hover=0.01:0.02 diagonal=0.02:0.04 square=0.02:0.04 fast=0.03:0.061 land=0.02:0.04)
set_tests_properties(fly_truth_paper_phases_multi_process PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The whole stack with the estimator flies the paper's experiments with the paper's sensing (20 Hz pose,
# 1 cm): hover RMS < 2.2 cm and max < 6.1 cm (the paper's hover result), z within 3 cm on the diagonal,
# the fast trajectory's RMS < 7.7 cm (the paper's 3-D figure). Composed and one process per component.
set(paper_bounds takeoff=0.05:0.1 hover=0.022:0.061 diagonal=0.05:0.1:0.03 square=0.05:0.1 fast=0.077:0.15 land=0.05:0.1)
add_test(NAME fly_paper_composed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_fly.py ${mav}
          ${MAVSTACK_SOURCE_DIR}/deploy/scenarios/paper.yaml 96
          --deploy ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_composed.yaml ${paper_bounds})
# One process per component, recorded, and asserted on the recording alone (`mav report`): the same
# bounds, plus every topic at its nominal rate and complete, no sequence gaps on reliable topics, and the
# estimator's error inside its 3-sigma bound 99 % of the time.
add_test(NAME fly_paper_multi_process_recorded
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_recording.py ${mav}
          ${MAVSTACK_SOURCE_DIR}/deploy/scenarios/paper.yaml 97 ${CMAKE_CURRENT_BINARY_DIR}/paper_multi_process
          ${paper_bounds})
set_tests_properties(fly_paper_composed fly_paper_multi_process_recorded PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# Scenario overrides reach the plant (the recorded wind is the scenario's), and the stack holds the paper's
# hover bound in a 2 m/s wind.
add_test(NAME fly_scenario_overrides_wind
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_overrides.py ${mav}
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/windy_hover.yaml 103 ${CMAKE_CURRENT_BINARY_DIR}/windy_hover.mcap)
set_tests_properties(fly_scenario_overrides_wind PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# The same lockstep scenario composed in one process and one process per component is the same flight
# (tests/flight/check_same_lockstep.py says how close and why not closer).
add_test(NAME fly_composed_equals_multi_process
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_same_lockstep.py ${mav}
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/short_lockstep.yaml 104 ${CMAKE_CURRENT_BINARY_DIR}
          ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_composed.yaml
          ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_multi_process.yaml)
set_tests_properties(fly_composed_equals_multi_process PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
# Lockstep at any load: the multi-process flight with both cores kept busy by three other processes is the
# flight of the idle machine, bit for bit (no timeout, no fallback: a lost sample is asked for again).
add_test(NAME fly_lockstep_identical_under_load
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_same_lockstep.py ${mav}
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/short_lockstep.yaml 170 ${CMAKE_CURRENT_BINARY_DIR}
          ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_multi_process.yaml
          ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_multi_process.yaml --busy 3 --strict)
# Hostile samples in a running lockstep flight (issue 21): a duplicate and a far-future IMU sample written
# mid-flight are counted by the estimator and the rate loop, nothing else is rejected, and the flight holds
# the paper's bounds (before, the far-future sample blinded the estimator for good).
add_executable(sample_injector flight/sample_injector.cpp)
target_link_libraries(sample_injector PRIVATE mavstack::dds mavstack::idl)
target_include_directories(sample_injector PRIVATE support)
add_test(NAME fly_injected_samples
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_injected.py ${mav} $<TARGET_FILE:sample_injector>
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/injected_lockstep.yaml 173 ${CMAKE_CURRENT_BINARY_DIR}/injected_samples
          takeoff=0.05:0.1 diagonal=0.05:0.1:0.03 land=0.05:0.1)
# The same composed in one process: there the estimator's ordered imu reader and the rate loop's share a
# participant (Fast DDS 2.9 aborted the process on the injector's first sample before reader_core.cpp made
# them agree on data sharing).
add_test(NAME fly_injected_samples_composed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_injected.py ${mav} $<TARGET_FILE:sample_injector>
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/injected_lockstep.yaml 174 ${CMAKE_CURRENT_BINARY_DIR}/injected_samples_composed
          --deploy ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_composed.yaml takeoff=0.05:0.1 diagonal=0.05:0.1:0.03 land=0.05:0.1)
set_tests_properties(fly_injected_samples fly_injected_samples_composed PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# Flights complete with 0 to 3 retries, and are the same flight.
add_test(NAME fly_lockstep_retries
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_lockstep_retries.py ${mav}
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/short_lockstep.yaml
          ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_multi_process.yaml 172 0 1 2 3)
set_tests_properties(fly_lockstep_identical_under_load fly_lockstep_retries PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)

# --set errors name the override as the source, with the key path, and exit 2 before anything starts.
set(plant_process ${MAVSTACK_SOURCE_DIR}/deploy/processes/stack/plant.yaml)
add_test(NAME config_error.set_bad_value
  COMMAND ${expect} 2 "--set plant.sim.seed=abc:2:9: seed: expected an integer, got 'abc'"
          -- ${mav} run ${plant_process} --set plant.sim.seed=abc)
add_test(NAME config_error.set_unknown_key
  COMMAND ${expect} 2 "--set plant.sim.wind.meen=1:3:11: wind: unknown key 'meen' (known: mean, gusts)"
          -- ${mav} run ${plant_process} --set plant.sim.wind.meen=1)
add_test(NAME config_error.set_unknown_component
  COMMAND ${expect} 2 "mav launch: --set plnt.mode=realtime: no component named 'plnt' (components: estimator, ..."
          -- ${mav} launch ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_multi_process.yaml --set plnt.mode=realtime)
add_test(NAME config_error.launch_bad_observers
  COMMAND ${expect} 2 "mav launch: --observers: expected 0..16, got 'one'"
          -- ${mav} launch ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_multi_process.yaml --observers one)
add_test(NAME config_error.run_bad_observers
  COMMAND ${expect} 2 "mav run: --observers: expected 0..16, got '17'" -- ${mav} run ${plant_process} --observers 17)

# The estimator node over DDS: initialization and reset on request.
add_executable(estimator_node_test estimation/estimator_node_test.cpp)
target_link_libraries(estimator_node_test PRIVATE mavstack::builtin mavstack::runtime mavstack::dds mavstack::config GTest::gtest_main)
gtest_discover_tests(estimator_node_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 120)

# One real-time flight (plant on the wall clock): it must fly; bounds loose for a noisy shared machine.
add_test(NAME fly_realtime_composed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_fly.py ${mav}
          ${MAVSTACK_SOURCE_DIR}/deploy/scenarios/realtime_hover.yaml 100
          takeoff=0.1:0.3 hover=0.1:0.3 diagonal=0.15:0.4 land=0.15:0.4)
set_tests_properties(fly_realtime_composed PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# The same, one process per component at SCHED_FIFO (or normal scheduling where that is not permitted).
add_test(NAME fly_realtime_multi_process_fifo
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_fly.py ${mav}
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/realtime_fifo_hover.yaml 108 takeoff=0.1:0.3 hover=0.1:0.3)
set_tests_properties(fly_realtime_multi_process_fifo PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# And the composed stack at SCHED_FIFO (deploy/deployments/sim_composed_fifo.yaml).
add_test(NAME fly_realtime_composed_fifo
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_fly.py ${mav}
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/realtime_fifo_hover.yaml 109
          --deploy ${MAVSTACK_SOURCE_DIR}/deploy/deployments/sim_composed_fifo.yaml takeoff=0.1:0.3 hover=0.1:0.3)
set_tests_properties(fly_realtime_composed_fifo PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# Crashed components (issue 20): each flight component killed -9 at hover and in the middle of the diagonal
# of a real-time flight; mav launch respawns it and the vehicle keeps tracking (tests/flight/check_kill.py).
set(kill_domain 177)
foreach(component estimator position_controller rate_controller allocator trajectory_service)
  add_test(NAME fly_realtime_kill_${component}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_kill.py ${mav}
            ${CMAKE_CURRENT_SOURCE_DIR}/flight/realtime_kill.yaml ${kill_domain} ${CMAKE_CURRENT_BINARY_DIR}/kill_${component}
            ${component})
  set_tests_properties(fly_realtime_kill_${component} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  math(EXPR kill_domain "${kill_domain} + 1")
endforeach()
# Sensor faults (issue 20): a pose dropout, an IMU spike, pose outliers and late poses, each against the
# clean flight of the same seed (tests/flight/check_sensor_faults.py).
add_test(NAME fly_sensor_clean
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_sensor_faults.py ${mav} --clean
          ${CMAKE_CURRENT_SOURCE_DIR}/flight/sensor_clean.yaml 182 ${CMAKE_CURRENT_BINARY_DIR}/sensor_clean)
set_tests_properties(fly_sensor_clean PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE FIXTURES_SETUP sensor_clean)
set(sensor_domain 183)
foreach(kind dropout spike outliers late)
  add_test(NAME fly_sensor_${kind}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_sensor_faults.py ${mav} ${kind}
            ${CMAKE_CURRENT_SOURCE_DIR}/flight/sensor_${kind}.yaml ${sensor_domain}
            ${CMAKE_CURRENT_BINARY_DIR}/sensor_${kind} ${CMAKE_CURRENT_BINARY_DIR}/sensor_clean)
  set_tests_properties(fly_sensor_${kind} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE FIXTURES_REQUIRED sensor_clean)
  math(EXPR sensor_domain "${sensor_domain} + 1")
endforeach()
# Rotors lost in flight (issue 20): the composed stack's rotor fault detector isolates each, the allocator
# takes it out of A, and the vehicle flies on and lands (tests/flight/check_rotor_loss.py: ROTORS LOSS_S).
foreach(spec "hover;187;0;9.0" "fast;188;1;10.5" "octo;189;0,3;9.0,9.5" "hexa_plus;190;0;9.0" "motor_stop;191;2;9.0")
  list(GET spec 0 name)
  list(GET spec 1 domain)
  list(GET spec 2 rotors)
  list(GET spec 3 losses)
  add_test(NAME fly_rotor_loss_${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flight/check_rotor_loss.py ${mav}
            ${CMAKE_CURRENT_SOURCE_DIR}/flight/rotor_loss_${name}.yaml ${domain} ${CMAKE_CURRENT_BINARY_DIR}/rotor_loss_${name}
            ${rotors} ${losses})
  set_tests_properties(fly_rotor_loss_${name} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()
add_subdirectory(recorder)

# Parameter identification from a recording (MCAP of the simulated excitation) equals the in-process run.
add_test(NAME sysid_offline_recording
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sysid/offline_sysid_test.sh ${mav} ${MAVSTACK_SOURCE_DIR}/deploy/vehicles/firefly.yaml)
set_tests_properties(sysid_offline_recording PROPERTIES TIMEOUT 180)

# Identification from an excitation flown through the stack and recorded; the report's convergence plot;
# the fast trajectory with the identified k within 10 % of the RMS with the true parameters.
add_test(NAME sysid_stack_excitation
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sysid/stack_excitation_test.sh ${mav} ${MAVSTACK_SOURCE_DIR} 106)
set_tests_properties(sysid_stack_excitation PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# The live sysid component over DDS.
add_executable(sysid_node_test sysid/sysid_node_test.cpp)
target_link_libraries(sysid_node_test PRIVATE mavstack::builtin mavstack::runtime mavstack::dds mavstack::config
  mavstack::sysid_excitation mavstack_sim_conversions mavstack::allocation mavstack::vehicle mavstack::common
  GTest::gtest_main)
gtest_discover_tests(sysid_node_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tsan TIMEOUT 180)

# DDS tests that host a process spec on a thread (support/hosted_process.hpp).
foreach(t control_nodes_test estimator_node_test plant_node_test trajectory_service_test sysid_node_test)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
endforeach()

# mav replay: argument and recording errors exit 2 naming the problem before any DDS entity exists; a
# recording replays (smoke); the estimator re-run on a replayed flight reproduces the recorded states.
set(replay_fixture ${CMAKE_CURRENT_BINARY_DIR}/replay_fixture.mcap)
add_test(NAME replay_cli.fixture COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/replay/make_fixture.py ${replay_fixture})
set_tests_properties(replay_cli.fixture PROPERTIES FIXTURES_SETUP replay_fixture)
function(replay_cli_test name expected)
  add_test(NAME replay_cli.${name} COMMAND ${expect} 2 "${expected}" -- ${mav} replay ${ARGN})
  set_tests_properties(replay_cli.${name} PROPERTIES FIXTURES_REQUIRED replay_fixture)
endfunction()
replay_cli_test(missing_file "mav replay: ${bad}/no_such.mcap: No such file or directory" ${bad}/no_such.mcap)
replay_cli_test(not_mcap "mav replay: ${bad}/nan_rate.yaml: not an MCAP file" ${bad}/nan_rate.yaml)
replay_cli_test(unknown_topic "mav replay: --topics: unknown topic 'imu_raw' (known: imu, pose, rotor_speeds, ..."
  ${replay_fixture} --topics imu,imu_raw)
replay_cli_test(topic_not_recorded "mav replay: topic 'pose' is not in the recording (recorded: imu)"
  ${replay_fixture} --topics pose)
replay_cli_test(unknown_schema_skipped
  "mav replay: warning: skipping channel 'other/thing': schema 'other::Thing' is not a mavstack type"
  ${replay_fixture} --topics pose)
replay_cli_test(negative_rate "mav replay: --rate: expected a number >= 0 (0: as fast as possible), got '-1'"
  ${replay_fixture} --rate -1)
replay_cli_test(rate_not_a_number "mav replay: --rate: expected a number >= 0 (0: as fast as possible), got 'fast'"
  ${replay_fixture} --rate fast)
add_test(NAME replay_cli.smoke COMMAND ${mav} replay ${replay_fixture} --rate 0 --wait-readers 0 --domain 144)
set_tests_properties(replay_cli.smoke PROPERTIES FIXTURES_REQUIRED replay_fixture TIMEOUT 30
  PASS_REGULAR_EXPRESSION "imu +mavstack/imu +2 sent")
add_test(NAME replay_estimator COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay_estimator.sh ${mav} 142 143)
# A real-time flight and a timed replay: alone, so that a loaded machine does not starve them.
set_tests_properties(replay_estimator PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# `mav report` on a recorded flight: plots, index.html, per-phase RMS equal to `mav fly --json`, exit 3
# without gnuplot, exit 2 for unreadable input, a truncated recording analysed up to the cut.
add_test(NAME mav_report_flight
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/report_flight.sh ${mav} ${MAVSTACK_SOURCE_DIR} 131)
set_tests_properties(mav_report_flight PROPERTIES TIMEOUT 300)
# Compression changes nothing a reader sees: one lockstep scenario recorded with none, zstd and lz4 chunks
# decodes to the same messages one by one, and mav report gives the same phase table and plot data.
add_test(NAME mav_report_compressed_same
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report/compare_compressed.py ${mav}
          ${CMAKE_CURRENT_SOURCE_DIR}/report/short.yaml 132 ${CMAKE_CURRENT_BINARY_DIR}/compressed_same)
set_tests_properties(mav_report_compressed_same PROPERTIES TIMEOUT 600)

# libFuzzer harnesses (MAVSTACK_FUZZ=ON, clang): ctest -L fuzz, scripts/fuzz.sh.
if(MAVSTACK_FUZZ)
  add_subdirectory(fuzz)
endif()
