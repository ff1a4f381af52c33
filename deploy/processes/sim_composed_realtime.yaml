# The whole stack flying the simulated FireFly, all in one process, in REAL TIME: plant, estimator, inversion
# controller, rate loop, allocator, trajectory service (the paper's Fig. 3 system on one participant).
process:
  name: sim_composed_realtime
components:
  - name: plant
    type: plant
    config:
      vehicle: ../vehicles/firefly.yaml
      sim_file: ../sim/default.yaml
      mode: realtime
      wait_for_readers: 2        # imu readers before the clock starts: estimator and rate loop (bounded wait)
      wait_for_pose_readers: 1   # pose readers too: the estimator
  - name: estimator
    type: estimator
    config_file: ../estimation/ekf.yaml
  - name: position_controller
    type: position_controller
    config_file: ../control/position_control.yaml
  - name: rate_controller
    type: rate_controller
    config:
      controller_file: ../control/rate_control.yaml
      trigger: imu               # real time: the rate loop runs on every IMU sample with the latest command
  - name: allocator
    type: allocator
    config:
      vehicle: ../vehicles/firefly.yaml
  - name: trajectory_service
    type: trajectory_service
    config:
      max_segments: 200
      geofence: {min: [-20, -20, 0], max: [20, 20, 10]}
