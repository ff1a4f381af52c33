process:
  name: p
components:
  - name: m
    type: latency_monitor
    config:
      topic: imu_raw
