# Demo, process 1 of 2: a synthetic 1 kHz IMU source. Run with `mav run deploy/processes/demo_source.yaml`.
process:
  name: demo_source          # participant name, shown in discovery and logs
  duration_s: 0              # 0: until SIGINT/SIGTERM or until every component has finished (s)
components:
  - name: imu_source
    type: demo_source
    config:
      rate_hz: 1000          # publication rate (Hz)
      count: 5000            # samples to publish, then finish (0: forever)
      wait_for_readers: 1    # wait for the monitor to match before publishing, instead of sleeping
      wait_timeout_s: 15     # ... at most this long (s)
