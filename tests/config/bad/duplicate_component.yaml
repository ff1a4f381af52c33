process:
  name: p
components:
  - name: a
    type: demo_source
  - name: a
    type: latency_monitor
