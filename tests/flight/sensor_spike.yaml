# tests/flight/sensor_clean.yaml with one IMU sample with a spike in the hover (tests/flight/check_sensor_faults.py).
scenario:
  name: sensor_spike
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 120
  sim:
    faults:
      imu_spike: [{time: 8.5, gyro: [3.0, -3.0, 2.0], accel: [40.0, -40.0, 60.0]}]   # one sample, in the hover
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 4.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
