# The simulated FireFly, lockstep (one process of the one-process-per-component deployments).
process:
  name: plant
components:
  - name: plant
    type: plant
    config:
      vehicle: ../../vehicles/firefly.yaml
      sim_file: ../../sim/default.yaml
      wait_for_readers: 2        # imu readers before the clock starts: estimator and rate loop
      wait_for_pose_readers: 1   # pose readers too: the estimator
