# The whole stack composed in one process, lockstep.
deployment:
  name: sim_composed
processes:
  - file: ../processes/sim_composed.yaml
