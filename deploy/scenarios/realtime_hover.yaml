# A short real-time flight: take off, hover, a diagonal, land, with the plant on the wall clock.
scenario:
  name: realtime_hover
  deployment: ../deployments/sim_composed_realtime.yaml
  timeout_s: 120              # wall-time bound (s)
phases:
  - {name: takeoff, trajectory: ../trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 5.0}
  - {name: diagonal, trajectory: ../trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
  - {name: land, trajectory: ../trajectories/land.yaml, settle_s: 1.0}
