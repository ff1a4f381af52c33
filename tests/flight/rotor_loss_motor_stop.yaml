# A motor that stops at hover (tests/flight/check_rotor_loss.py): the FireFly's rotor 3 ignores its
# commands from 9 s of plant time and spins down (faults.motor_stop; its measured speed shows it, unlike a
# lost propeller); the detector isolates it from the speeds, and the vehicle flies on and lands.
scenario:
  name: rotor_loss_motor_stop
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 180
  sim:
    faults:
      motor_stop: [{time: 9.0, rotor_index: 2}]
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 8.0}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
