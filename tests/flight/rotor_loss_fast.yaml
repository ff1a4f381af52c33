# A rotor lost on the paper's fast trajectory (Fig. 9, 3.5 m/s; tests/flight/check_rotor_loss.py): the
# FireFly loses rotor 2's thrust 2 s into the trajectory (10.5 s of plant time), flies it on without the
# rotor and lands. Composed lockstep stack (the detector is part of it).
scenario:
  name: rotor_loss_fast
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 180
  sim:
    faults:
      rotor_loss: [{time: 10.5, rotor_index: 1, thrust_fraction: 0.0}]
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 2.0}
  - {name: fast, trajectory: ../../deploy/trajectories/fast_3d.yaml, settle_s: 2.0}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
