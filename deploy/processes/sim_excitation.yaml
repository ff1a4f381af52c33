# The composed lockstep stack (deploy/processes/sim_composed.yaml) with the identification excitation
# (Sec. III-D, Fig. 5) between the outer loop and the rate loop: during the flight phase named
# `excitation`, the component `excitation` adds deploy/scenarios/excitation.yaml's rate chirps and thrust
# sine to the outer loop's commands, which keeps holding position. Flown by
# deploy/scenarios/excitation_flight.yaml; `mav sysid` identifies k on the recording.
process:
  name: sim_excitation
components:
  - name: plant
    type: plant
    config:
      vehicle: ../vehicles/firefly.yaml
      sim_file: ../sim/default.yaml
      wait_for_readers: 2        # imu readers before the clock starts: estimator and rate loop
      wait_for_pose_readers: 1   # pose readers too: the estimator
  - name: estimator
    type: estimator
    config_file: ../estimation/ekf.yaml
  - name: position_controller
    type: position_controller
    config_file: ../control/position_control.yaml
  - name: excitation
    type: excitation
    config:
      excitation_file: ../scenarios/excitation.yaml
      phase: excitation
      output_suffix: /excited
  - name: rate_controller
    type: rate_controller
    config:
      controller_file: ../control/rate_control.yaml
      command_suffix: /excited   # the excited commands, not the outer loop's
  - name: allocator
    type: allocator
    config:
      vehicle: ../vehicles/firefly.yaml
  - name: trajectory_service
    type: trajectory_service
    config:
      max_segments: 200
      geofence: {min: [-20, -20, 0], max: [20, 20, 10]}
