# Pose + IMU error-state EKF (Sec. II-A, Eq. 1), read by mavstack::estimation::load_ekf_file.
# Every key is optional and shown here at its default; the noise values match the simulator's
# ADIS16448-like IMU and Sec. V motion capture (deploy/sim/default.yaml).
# Frames: W world (z up), B body (x forward, y left, z up), S pose sensor (= B unless calibrated).
gravity: 9.81                    # g along -z_W (m/s^2)
imu:                             # continuous-time densities; discrete Q = density^2 * dt
  gyro_noise_density: 1.1519e-04 # gyro white noise (rad/s/sqrt(Hz))
  gyro_random_walk: 3.8785e-05   # gyro bias random walk (rad/s^2/sqrt(Hz))
  accel_noise_density: 2.2556e-03  # accelerometer white noise (m/s^2/sqrt(Hz))
  accel_random_walk: 6.0e-03     # accelerometer bias random walk (m/s^3/sqrt(Hz))
pose:                            # used when a pose carries no covariance of its own
  position_sigma: 0.01           # position noise per W axis (m)
  attitude_sigma: 0.0087266      # attitude noise per axis of a small rotation in S (rad); 0.5 deg
init:                            # initialization from the first poses
  duration: 0.5                  # poses and IMU collected before the first estimate (s)
  min_poses: 2                   # at least this many poses (count)
  velocity_from_poses: false     # false: v = 0; true: from the last two poses (bool)
  velocity_sigma: 0.1            # initial velocity std per axis (m/s)
  gyro_bias_sigma: 0.01          # gyro-bias prior std when not at rest (rad/s)
  accel_bias_sigma: 0.1          # accelerometer-bias prior std (m/s^2)
  stationary_gyro_std: 0.02      # at rest if every gyro axis' std is below this (rad/s), ...
  stationary_accel_tol: 0.3      # ... | |mean f_B| - g | below this (m/s^2) ...
  stationary_position_tol: 0.05  # ... and the poses spread less than this (m); then b_w = mean gyro
calibration:                     # online pose-sensor calibration; adds 7 error states (15 -> 22)
  enabled: false                 # (bool)
  initial_scale: 1.0             # lambda_0 in z_p = lambda (p_W + R_WB p_BS) (dimensionless)
  scale_sigma: 0.1               # prior std of lambda (dimensionless)
  initial_p_BS: [0.0, 0.0, 0.0]  # sensor origin in B (m)
  p_BS_sigma: 0.1                # prior std per axis (m)
  initial_rpy_BS_deg: [0.0, 0.0, 0.0]  # R_BS = Rz(yaw) Ry(pitch) Rx(roll), [roll, pitch, yaw] (deg)
  attitude_BS_sigma: 0.1         # prior std per axis of a small rotation in S (rad)
buffer_duration: 0.25            # IMU steps (state + covariance) kept for delayed poses (s)
imu_rate_hz: 1000                # nominal IMU rate; sizes the buffer only (Hz)
max_imu_gap: 0.02                # a longer IMU step is counted as a gap (s)
future_tolerance: 0.01           # a pose up to this far ahead of the IMU waits for it (s)
gate_chi2: 22.46                 # Mahalanobis gate on the 6-dof pose residual; chi2(6) at 99.9% (dimensionless)
max_consecutive_rejections: 20   # then re-initialize from the poses (count; 1 s at 20 Hz)
pose_timeout: 0.2                # no accepted pose this long: degraded, dead reckoning (s)
