# A rotor lost at hover (tests/flight/check_rotor_loss.py): the FireFly (hexa_x) takes off, hovers, loses
# rotor 1's thrust at 9 s of plant time (the motor keeps spinning: a propeller lost), flies on without it
# once the detector has isolated it, and lands. Composed lockstep stack (the detector is part of it).
scenario:
  name: rotor_loss_hover
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 180
  sim:
    faults:
      rotor_loss: [{time: 9.0, rotor_index: 0, thrust_fraction: 0.0}]
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 8.0}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
