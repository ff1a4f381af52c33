# Demo, process 2 of 2: measures rate, losses and latency of the `imu` topic once per second.
process:
  name: demo_monitor
components:
  - name: imu_monitor
    type: latency_monitor
    config:
      topic: imu                 # topic key of idl/topics.yaml
      report_period_s: 1.0       # one line per period (s)
      finish_after_idle_s: 1.0   # exit once the stream has been silent this long (s)
