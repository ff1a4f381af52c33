# Scenario overrides at work: the composed lockstep stack hovers in a constant 2 m/s wind along x_W set by
# this file (laid over the plant's deploy/sim/default.yaml), with its own seed. The outer loop has no
# integrator, so the drag becomes a steady offset, which must stay within the paper's hover bound
# (tests/flight/check_overrides.py checks that, and that every recorded ground-truth sample has this wind).
scenario:
  name: windy_hover
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 120
  seed: 5
  sim:
    wind:
      mean: [2.0, 0.0, 0.0]
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 4.0}
  - {name: hover, hover_s: 6.0}
