# Two rotors lost at hover on the octo_x example (tests/flight/check_rotor_loss.py): rotor 1's thrust at
# 9 s, rotor 4's at 9.5 s of plant time, each isolated and taken out of A in turn; the vehicle then flies
# the diagonal on six rotors and lands. Composed lockstep stack (the detector is part of it).
scenario:
  name: rotor_loss_octo
  deployment: ../../deploy/deployments/sim_composed.yaml
  vehicle: ../../deploy/vehicles/octo_x.yaml
  timeout_s: 180
  sim:
    faults:
      rotor_loss: [{time: 9.0, rotor_index: 0, thrust_fraction: 0.0}, {time: 9.5, rotor_index: 3, thrust_fraction: 0.0}]
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 8.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
