# Parameter identification (Sec. III-D, Fig. 5) flown through the DDS stack: take off to 1 m, then the
# excitation of deploy/scenarios/excitation.yaml (2 s rest, roll, pitch and yaw rate chirps of up to
# +-2 rad/s, a thrust sine; 28 s) added to the outer loop's commands by the `excitation` component while
# the loop holds position, then land. Record it and identify k on the recording:
#   mav fly deploy/scenarios/excitation_flight.yaml --record x.mcap
#   mav sysid x.mcap --vehicle deploy/vehicles/firefly.yaml --phase excitation --truth deploy/vehicles/firefly.yaml
scenario:
  name: excitation_flight
  deployment: ../deployments/sim_excitation.yaml
  timeout_s: 300
phases:
  - {name: takeoff, trajectory: ../trajectories/takeoff.yaml, settle_s: 2.0}
  - {name: excitation, hover_s: 28.0}
  - {name: land, trajectory: ../trajectories/land.yaml, settle_s: 1.0}
