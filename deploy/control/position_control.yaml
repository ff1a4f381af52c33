# Inversion-based outer loop (Sec. III-B), components/position_control. Loaded by
# load_inversion_controller_config(); every key is optional and shown with its default.
# Tuned for the FireFly with 20 Hz pose fused with a 1 kHz IMU, rate loop K_w = 20 1/s.

# Closed-loop poles per axis (rad/s, real, < 0): [position, position, jerk loop].
# Position error modes tau = 0.5 s and 0.33 s; the jerk (tilt) loop tau = 0.125 s, 2.5x slower
# than the rate loop (1/20 s). With that lag the jerk and rate modes become -7.7 +- 11.2j
# (damping 0.57) and the position modes stay near -2.3: faster jerk poles need a faster rate loop.
poles_xy: [-2.0, -3.0, -8.0]
# z: the thrust realizes u_a at once, so z has the first two poles; the third applies to the part
# of the z error that is flown by tilting (only when tilted).
poles_z: [-2.5, -3.5, -8.0]
yaw_kp: 2.0               # yaw error -> yaw rate (1/s)
yaw_ki: 0.0               # yaw error integral -> yaw rate (1/s^2); 0 = P only
yaw_integral_max: 0.3     # anti-windup bound of the integral term (rad/s)
yaw_feedforward: exact    # yaw-rate feed-forward: exact (for yaw = heading of x_B) or eq8 (as printed)
gravity: 9.81             # g (m/s^2)
thrust_min: 2.0           # lower clamp of T (m/s^2): keeps the division of Eq. 14 safe in free fall
thrust_max: 18.0          # upper clamp of T (m/s^2), below the FireFly's ~2 g
max_rate_xy: 4.0          # limit of |(w_x, w_y)| (rad/s)
max_rate_z: 2.0           # limit of |w_z| (rad/s)
accel_filter_cutoff_hz: 30.0  # low-pass of the measured acceleration (Hz); 0 = off
max_state_gap_s: 0.05     # a stamp step back, or forward by more than this (s), gives the fallback
fallback_level_gain: 2.0  # fallback: roll/pitch toward level, rate per tilt (1/s)
