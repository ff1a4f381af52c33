# Config of component "sysid" (components/sysid): identifies k = [k_wx k_wy k_wz k_T] of
# Eq. 18 from imu and rotor_speeds, logs the estimates with std and convergence time, and writes the
# lumped vehicle file on stop. Read by load_sysid_node_config; paths relative to this file.
vehicle: ../vehicles/firefly.yaml   # geometry -> A (Eq. 15), c_rpm -> sigma_m (Eq. 19); required
output: firefly_identified.yaml     # identified lumped vehicle file, written on stop; required
report_period_s: 1.0                # log the estimates every this much sample time (s)
max_duration_s: 300.0               # estimation stops after this long (s): memory stays bounded
max_pair_age_s: 0.005               # an IMU sample pairs with rotor speeds at most this far apart (s)
options:                            # estimator (SysidOptions), every key optional, shown at its default
  rest_duration_s: 1.0              # first seconds at rest (w = 0): gyro bias = mean gyro (s)
  gyro_noise_sigma: 3.64e-3         # per-sample gyro std (rad/s): ADIS16448 1.15e-4 rad/s/sqrt(Hz) at 1 kHz
  accel_noise_sigma: 0.0713         # per-sample accelerometer std (m/s^2): 2.26e-3 m/s^2/sqrt(Hz) at 1 kHz
  estimate_accel_bias: true         # fit the z accelerometer bias with k_T (needs thrust variation)
  min_rotor_speed_rad_s: 150.0      # samples with a slower rotor are skipped (idle on the ground) (rad/s)
  unmodeled_accel_density: 0.05     # EKF process noise for what Eq. 20 lacks (rad/s^2/sqrt(Hz))
  initial_k_w: [0.0, 0.0, 0.0]      # EKF prior of k_wx, k_wy, k_wz (rad/s^2 per rad^2/s^2)
  initial_k_w_sigma: [1.0e-3, 1.0e-3, 1.0e-3]  # its std: far wider than any multicopter's k
  max_gap_s: 0.05                   # a larger gap between samples restarts the EKFs' rate state (s)
  trace_period_s: 0.1               # history of the estimates (convergence times, --csv) (s)
  convergence_tolerance: 0.01       # converged: stays within this fraction of the final value
