process:
  name: p
  cpus: [0, -1]
components:
  - {name: a, type: demo_source}
