# The plant alone, lockstep: each 1 ms step waits for the rotor command that answers its IMU sample.
process:
  name: plant
  clock: lockstep                        # lockstep | realtime (a deployment's `clock:` overrides it)
  lockstep:                              # the protocol (components/runtime/include/mavstack/runtime/lockstep.hpp)
    timeout_s: 0.05                      # wall time to wait for an answer before sending the step again (s)
    retries: 1                           # re-sends as plain requests, then final calls (fallbacks may answer)
    fallback_after_s: 1.0                # final calls for this long, then last calls (every component answers)
    give_up_s: 5.0                       # no answer at all for this long: step on with the last command
components:
  - name: plant
    type: plant
    config:
      vehicle: ../vehicles/firefly.yaml  # physics and rotor layout (the allocator's geometry plugin)
      sim_file: ../sim/default.yaml      # sensors, wind, faults, seed, integration
      duration_s: 0                      # simulated time to run (s); 0: until stopped
      wait_for_readers: 1                # the stack's imu readers to match before the clock starts
      wait_for_pose_readers: 0           # ... pose readers (the estimator's)
      wait_for_truth_readers: 0          # ... ground_truth readers (a scenario runner's)
      extra_readers: 0                   # readers outside the stack (a recorder; mav fly --record sets 1),
                                         # added to each count above that is not 0
      discovery_timeout_s: 15            # ... waited at most this long (s)
