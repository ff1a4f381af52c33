process:
  name: p
  realtime_priority: 120
components:
  - {name: a, type: demo_source}
