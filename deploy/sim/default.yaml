# Plant simulator, the paper's test conditions (Sec. V): 1 kHz IMU (ADIS16448-like), pose at
# 20 Hz with 1 cm noise, no wind, no faults. Read by mavstack::sim::load_sim_file; every key is
# optional and shown here at its default. Frames: W world (z up), B body (x forward, y left, z up).
seed: 1                          # every noise source derives its own generator from it (integer)
integration:
  step: 0.001                    # base step; gusts are updated once per base step (s)
  substeps: 4                    # RK4 steps per base step; step/substeps (250 us) is the time grid
initial:
  position: [0.0, 0.0, 0.0]      # centre of mass in W (m); z = 0 starts landed, z > 0 in the air
  yaw_deg: 0.0                   # heading about z_W (deg)
aerodynamics:
  body_drag: [0.06, 0.06, 0.12]  # linear drag per B axis, F_B = -body_drag .* v_air_B (N/(m/s))
  rotor_drag: 8.06428e-05        # per rotor F = -rotor_drag * n * in-plane hub air velocity (N/(m/s)/(rad/s))
wind:
  mean: [0.0, 0.0, 0.0]          # constant wind in W (m/s)
  gusts:                         # Dryden (MIL-F-8785C) longitudinal form on each W axis
    enabled: false               # adds the gusts to the mean wind (bool)
    sigma: [1.5, 1.5, 0.77]      # turbulence intensity per W axis (m/s); light turbulence at 3 m
    length_scale: [23.0, 23.0, 3.05]  # turbulence length scale per W axis (m); MIL-F-8785C at 10 ft
    airspeed: 0.0                # V of the frozen-field model (m/s); 0: |mean|, at least 0.5
sensors:
  imu:                           # at the centre of mass, axes along B
    rate_hz: 1000                # sample rate (Hz); period a multiple of the substep
    gyro_noise_density: 1.1519e-04   # white noise (rad/s/sqrt(Hz)); ADIS16448: 0.0066 deg/s/sqrt(Hz)
    gyro_random_walk: 3.8785e-05     # bias random walk (rad/s^2/sqrt(Hz)); RotorS/Kalibr ADIS16448
    gyro_initial_bias: [0.0, 0.0, 0.0]   # bias at t = 0 (rad/s), B
    accel_noise_density: 2.2556e-03  # white noise (m/s^2/sqrt(Hz)); ADIS16448: 0.23 mg/sqrt(Hz)
    accel_random_walk: 6.0e-03       # bias random walk (m/s^3/sqrt(Hz)); RotorS/Kalibr ADIS16448
    accel_initial_bias: [0.0, 0.0, 0.0]  # bias at t = 0 (m/s^2), B
  pose:                          # motion capture
    rate_hz: 20                  # sample rate (Hz)
    position_sigma: 0.01         # white noise per W axis (m)
    attitude_sigma_deg: 0.5      # white noise per axis of a small rotation in B (deg)
    latency: 0.0                 # delivered this long after the time it is valid for (s), 0..1
  rotor_speeds:                  # measured speeds, integers 1..200 times c_m (eq. 19)
    rate_hz: 1000                # sample rate (Hz)
  ground_truth:
    rate_hz: 1000                # sample rate (Hz)
faults:                          # each list optional, times in simulated seconds from start
  rotor_loss: []                 # [{time (s), rotor_index (0-based), thrust_fraction (0..1, default 0)}]: the motor spins on
  motor_stop: []                 # [{time (s), rotor_index (0-based)}]: the motor ignores commands and spins down
  pose_dropout: []               # [{start (s), duration (s)}]: no pose valid in [start, start + duration)
  imu_spike: []                  # [{time (s), gyro: [x, y, z] (rad/s), accel: [x, y, z] (m/s^2)}], added once
  pose_outliers:                 # a random fraction of the poses off by min..max m in a random direction
    fraction: 0.0                # 0..1; 0: none
    min: 0.3                     # (m)
    max: 1.0                     # (m)
