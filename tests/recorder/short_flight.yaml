# A short real-time flight of the whole stack (composed, plant on the wall clock at 1 kHz) for the
# recorder's end-to-end test: every topic of the loop at its nominal rate, a trajectory request and its
# reply, the latched trajectory, status. Real time rather than lockstep: a lockstep flight this short ends
# in well under a second of wall time, before a late-joining recorder has always finished discovery.
scenario:
  name: recorder_short_flight
  deployment: ../../deploy/deployments/sim_composed_realtime.yaml
  timeout_s: 120
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 0.5}
  - {name: hover, hover_s: 2.0}
