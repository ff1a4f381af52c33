# Scenario: outdoors in a 2 m/s wind with Dryden gusts, a late pose (30 ms, as in the independent
# simulation of PAPER-NOTES), a pose dropout, one IMU spike and the loss of rotor 4 at 20 s.
# Keys and units as documented in deploy/sim/default.yaml; absent keys keep their defaults.
seed: 7                          # (integer)
wind:
  mean: [2.0, 0.0, 0.0]          # (m/s), W
  gusts:
    enabled: true                # (bool)
    sigma: [1.5, 1.5, 0.77]      # (m/s) per W axis
    length_scale: [23.0, 23.0, 3.05]  # (m) per W axis
sensors:
  pose:
    latency: 0.03                # (s)
faults:
  rotor_loss:
    - {time: 20.0, rotor_index: 3, thrust_fraction: 0.0}   # (s), 0-based, (0..1)
  pose_dropout:
    - {start: 10.0, duration: 0.5}                          # (s), (s)
  imu_spike:
    - {time: 5.0, gyro: [0.0, 0.0, 3.0], accel: [30.0, 0.0, 0.0]}  # (s), (rad/s), (m/s^2)
