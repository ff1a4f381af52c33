# tests/flight/sensor_clean.yaml with every pose delivered 80 ms late (tests/flight/check_sensor_faults.py).
scenario:
  name: sensor_late
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 120
  sim:
    sensors:
      pose: {latency: 0.08}   # stamped when valid, delivered 80 ms later
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 4.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
