# Runs until stopped: a process for the restart test.
process:
  name: long_monitor
components:
  - name: mon
    type: latency_monitor
