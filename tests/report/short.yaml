# A short flight for the `mav report` end-to-end test (tests/report/report_flight.sh): take off to 1 m,
# hover 3 s, land; lockstep and composed, so it takes a few seconds of wall time.
scenario:
  name: report_short
  deployment: ../../deploy/deployments/sim_composed.yaml
  timeout_s: 120              # wall-time bound of the whole flight (s)
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 0.5}
  - {name: hover, hover_s: 3.0}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 0.5}
