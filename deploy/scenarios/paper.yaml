# The paper's experiments (Sec. V) in simulation, with the paper's sensing: 1 kHz IMU, 20 Hz pose with
# sigma 1 cm (deploy/sim/default.yaml), fused by the estimator. Default deployment: one process per
# component, lockstep (`mav fly deploy/scenarios/paper.yaml --deploy deploy/deployments/sim_composed.yaml`
# composes them in one process).
scenario:
  name: paper
  deployment: ../deployments/sim_multi_process.yaml
  timeout_s: 600              # wall-time bound of the whole flight (s)
phases:
  - {name: takeoff, trajectory: ../trajectories/takeoff.yaml, settle_s: 2.0}    # 0 -> 1 m
  - {name: hover, hover_s: 10.0}                                                  # Sec. V: 2.2 cm RMS
  - {name: diagonal, trajectory: ../trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}  # Fig. 6
  - {name: square, trajectory: ../trajectories/square_1m5_jerk.yaml, settle_s: 0.5}            # Figs. 7-8
  - {name: fast, trajectory: ../trajectories/fast_3d.yaml, settle_s: 0.5}                       # Fig. 9, 3.5 m/s
  - {name: land, trajectory: ../trajectories/land.yaml, settle_s: 1.0}
