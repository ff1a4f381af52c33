# The same two demo components composed in one process (one participant): no code change, only config.
process:
  name: demo_composed
components:
  - name: imu_source
    type: demo_source
    config:
      rate_hz: 1000
      count: 3000
      wait_for_readers: 1
  - name: imu_monitor
    type: latency_monitor
    config:
      topic: imu
      finish_after_idle_s: 1.0
