# End-to-end latency and CPU in real time (docs/BENCHMARKS.md, "End-to-end loop"): the plant on the wall
# clock at 1 kHz, a take-off and 20 s of hover, recorded; `mav report` gives the latency per hop
# (imu -> vehicle_state -> rate_thrust_command -> angular_accel_thrust -> rotor_command) from the
# recording. Default: one process per component; --deploy deploy/deployments/sim_composed.yaml composes.
scenario:
  name: latency
  deployment: ../deployments/sim_multi_process.yaml
  clock: realtime
  timeout_s: 120
phases:
  - {name: takeoff, trajectory: ../trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 20.0}
