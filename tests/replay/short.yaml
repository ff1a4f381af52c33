# A short real-time flight of the whole stack composed in one process, for the replay test
# (tests/replay/replay_estimator.sh): take off to 1 m, hover, land; about 15 s. Real time, not lockstep:
# replay keeps the recorded wall-clock timing, and a lockstep flight runs about 7 times faster than real
# time, so `--rate 2` would send its imu at some 14 kHz, more than a best-effort reader on a shared
# machine takes without losses.
scenario:
  name: replay_short
  deployment: ../../deploy/deployments/sim_composed_realtime.yaml
  timeout_s: 120              # wall-time bound of the whole flight (s)
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}  # 0 -> 1 m
  - {name: hover, hover_s: 3.0}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
