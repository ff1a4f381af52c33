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
      wait_for_readers: 1                # imu readers to match before the clock starts
      discovery_timeout_s: 15            # ... waited at most this long (s)
