# The control stack flying the simulated FireFly on perfect state (truth_state instead of the estimator),
# all in one process, lockstep: the baseline that isolates control from estimation.
process:
  name: sim_truth_composed
components:
  - name: plant
    type: plant
    config:
      vehicle: ../vehicles/firefly.yaml
      sim_file: ../sim/default.yaml
      wait_for_readers: 1        # the rate loop
  - name: state
    type: truth_state
  - name: position_controller
    type: position_controller
    config_file: ../control/position_control.yaml
  - name: rate_controller
    type: rate_controller
    config:
      controller_file: ../control/rate_control.yaml
  - name: allocator
    type: allocator
    config:
      vehicle: ../vehicles/firefly.yaml
  - name: trajectory_service
    type: trajectory_service
    config:
      max_segments: 200
      geofence: {min: [-20, -20, 0], max: [20, 20, 10]}   # waypoints must lie inside (m)
