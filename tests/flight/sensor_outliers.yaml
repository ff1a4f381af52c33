# tests/flight/sensor_clean.yaml with 1 % of the poses off by 0.3-1 m (tests/flight/check_sensor_faults.py).
scenario:
  name: sensor_outliers
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 120
  sim:
    faults:
      pose_outliers: {fraction: 0.01, min: 0.3, max: 1.0}
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 4.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
