# The short lockstep flight of check_same_lockstep.py, one process per component, with one more reader of imu, pose and
# ground truth for the plant to wait for: tests/flight/sample_injector.cpp (besides the recorder, which
# `mav fly --record` counts itself). Flown by tests/flight/check_injected.py.
scenario:
  name: injected_lockstep
  deployment: ../../deploy/deployments/sim_multi_process.yaml
  timeout_s: 180
  set: [plant.extra_readers=2]
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 0.5}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
