# The plant alone, lockstep: each 1 ms step waits for the rotor command that answers its IMU sample.
process:
  name: plant
components:
  - name: plant
    type: plant
    config:
      vehicle: ../vehicles/firefly.yaml  # physics and rotor layout (the allocator's geometry plugin)
      sim_file: ../sim/default.yaml      # sensors, wind, faults, seed, integration
      mode: lockstep                     # lockstep | realtime
      lockstep_timeout_s: 0.05           # wall time to wait for an answer before re-sending the IMU sample (s)
      lockstep_retries: 2                # re-sends before stepping on with the last command (a counted timeout)
      duration_s: 0                      # simulated time to run (s); 0: until stopped
      wait_for_readers: 1                # the stack's imu readers to match before the clock starts
      wait_for_pose_readers: 0           # ... pose readers (the estimator's)
      wait_for_truth_readers: 0          # ... ground_truth readers (a scenario runner's)
      extra_readers: 0                   # readers outside the stack (a recorder; mav fly --record sets 1),
                                         # added to each count above that is not 0
      discovery_timeout_s: 15            # ... waited at most this long (s)
