# The control stack on perfect state (truth_state), composed in one process, lockstep.
deployment:
  name: sim_truth_composed
processes:
  - file: ../processes/sim_truth_composed.yaml
