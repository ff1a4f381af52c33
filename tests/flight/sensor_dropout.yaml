# tests/flight/sensor_clean.yaml with no pose for 2 s in the hover (tests/flight/check_sensor_faults.py).
scenario:
  name: sensor_dropout
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 120
  sim:
    faults:
      pose_dropout: [{start: 7.5, duration: 2.0}]   # in the hover (6.5 s to 10.5 s of plant time)
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 4.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
