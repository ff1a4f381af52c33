# A short lockstep flight (take off, a diagonal, land) flown once per deployment by
# tests/flight/check_same_lockstep.py: the composed and the multi-process stack must fly the same flight.
scenario:
  name: short_lockstep
  deployment: ../../deploy/deployments/sim_multi_process.yaml
  timeout_s: 180
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
