# Take off, hover, land on perfect state: the control baseline without estimation.
scenario:
  name: truth_hover
  deployment: ../deployments/sim_truth_composed.yaml
  timeout_s: 300              # wall-time bound of the whole flight (s)
phases:
  - {name: takeoff, trajectory: ../trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 10.0}
  - {name: diagonal, trajectory: ../trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
  - {name: square, trajectory: ../trajectories/square_1m5_jerk.yaml, settle_s: 0.5}
  - {name: fast, trajectory: ../trajectories/fast_3d.yaml, settle_s: 0.5}
  - {name: land, trajectory: ../trajectories/land.yaml, settle_s: 1.0}
