# deploy/scenarios/latency.yaml with the rate loop answering the outer loop's command of each IMU sample
# (trigger: command) instead of every IMU sample with the latest command: the loop of the paper's Fig. 3
# as one serial chain plant IMU -> estimator -> controller -> rate loop -> allocator -> plant, whose
# per-hop and total latency docs/BENCHMARKS.md compares with bare Fast DDS hops. A benchmark setting only:
# in this mode a dead outer loop leaves the real-time plant without new rotor commands.
scenario:
  name: latency_serial
  deployment: ../deployments/sim_multi_process.yaml
  clock: realtime
  set: ["rate_controller.trigger=command"]
  timeout_s: 120
phases:
  - {name: takeoff, trajectory: ../trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 20.0}
