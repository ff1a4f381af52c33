# The whole stack flying the simulated FireFly, all in one process: plant, estimator, inversion controller,
# rate loop, allocator, trajectory service (the paper's Fig. 3 system on one participant), and the rotor
# fault detector, which tells the allocator a rotor it has isolated (in this process it sees every
# sample of the lockstep chain in step). Lockstep unless
# the deployment or scenario says `clock: realtime`.
process:
  name: sim_composed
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
      geofence: {min: [-20, -20, 0], max: [20, 20, 10]}
  - name: rotor_fault_detector
    type: rotor_fault_detector
    config:
      vehicle: ../vehicles/firefly.yaml
