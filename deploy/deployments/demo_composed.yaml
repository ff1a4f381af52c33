# The same two demo components composed in one process.
deployment:
  name: demo_composed
processes:
  - file: ../processes/demo_composed.yaml
