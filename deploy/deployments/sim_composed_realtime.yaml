# The whole stack composed in one process, the plant on the wall clock at 1 kHz.
deployment:
  name: sim_composed_realtime
processes:
  - file: ../processes/sim_composed_realtime.yaml
