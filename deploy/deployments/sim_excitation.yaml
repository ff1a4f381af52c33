# The composed lockstep stack with the identification excitation (deploy/processes/sim_excitation.yaml).
deployment:
  name: sim_excitation
processes:
  - file: ../processes/sim_excitation.yaml
