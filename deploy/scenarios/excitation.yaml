# Excitation flight for parameter identification (Sec. III-D, Fig. 5): read by
# mavstack::sysid::load_excitation_file; flown in the plant core by `mav sysid --simulate` and the
# sysid tests with a test/tool-only controller (position hold, attitude PD with the plant's own
# mixing), not by the stack. Starts in the air at rest; 2 s of hover give the estimator its rest
# period (gyro bias), then one axis at a time (the model of Eq. 20 has no gyroscopic coupling, so
# the axes are not excited together) with a thrust sine throughout. Times from the start (s).
excitation:
  vehicle: ../vehicles/firefly.yaml   # physical-form vehicle: the plant, the truth, A (Eq. 15)
  sim: ../sim/default.yaml            # plant sensors and noise (optional; default: SimConfig defaults)
  duration: 28.0                      # flight length (s); identification must converge within 30 s
  hover_position: [0.0, 0.0, 2.0]     # start and hold point in W (m), z > 0
  # Per axis a rate chirp: attitude offset env(t) A / w(t) sin(phi(t)), rate ~ A cos(phi(t)),
  # frequency linear from frequency_start to frequency_end (Hz) over duration (s), amplitude A
  # (rad/s), raised-cosine fade in/out over ramp (s); duration 0 leaves the axis alone.
  # Fades of about one period keep the fade's own rate (envelope' A / w) small.
  roll:  {start: 2.0, duration: 7.5, amplitude: 2.0, frequency_start: 0.8, frequency_end: 1.5, ramp: 1.25}
  pitch: {start: 9.5, duration: 7.5, amplitude: 2.0, frequency_start: 0.8, frequency_end: 1.5, ramp: 1.25}
  # Yaw authority of the FireFly is ~2 rad/s^2 (k_wz A_3 n at hover thrust): a smaller chirp,
  # peak angular acceleration A 2 pi f = 1.6 rad/s^2.
  yaw:   {start: 17.0, duration: 10.5, amplitude: 1.0, frequency_start: 0.2, frequency_end: 0.25, ramp: 2.5}
  # Collective thrust T + A sin(2 pi f t) (A in m/s^2, f in Hz) after the rest period.
  thrust: {start: 2.0, duration: 25.5, amplitude: 2.0, frequency: 0.5, ramp: 0.5}
