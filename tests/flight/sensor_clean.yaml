# The clean flight of the sensor-fault tests (tests/flight/check_sensor_faults.py): the composed lockstep
# stack takes off, hovers and flies the diagonal. The faulty flights are this one with one fault laid
# over the plant's sim config (sensor_*.yaml), same seed: in lockstep the difference is the fault's.
scenario:
  name: sensor_clean
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 120
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 4.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
