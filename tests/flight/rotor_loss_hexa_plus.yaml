# A rotor lost at hover on the FireFly in the plus layout (deploy/vehicles/hexa_plus.yaml;
# tests/flight/check_rotor_loss.py): rotor 1's thrust at 9 s of plant time. Composed lockstep stack.
scenario:
  name: rotor_loss_hexa_plus
  deployment: ../../deploy/deployments/sim_composed.yaml
  vehicle: ../../deploy/vehicles/hexa_plus.yaml
  timeout_s: 180
  sim:
    faults:
      rotor_loss: [{time: 9.0, rotor_index: 0, thrust_fraction: 0.0}]
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 8.0}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
