# Body-rate loop (Sec. III-C), components/rate_control. Loaded by load_rate_controller_config();
# every key is optional and shown with its default.
k_w: [20.0, 20.0, 8.0]    # K_w per axis roll, pitch, yaw (1/s): dw/dt_cmd = K_w (w_cmd - w_meas)
command_timeout_s: 0.05   # a rate command older than this at the IMU stamp is not flown (s)
fallback_thrust: 9.81     # T while the command is stale or missing: hover, g (m/s^2)
fallback_level_gain: 2.0  # stale command: roll/pitch toward level, rate per tilt (1/s)
fallback_max_rate: 1.0    # stale command: limit of the levelling rate |(w_x, w_y)| (rad/s)
