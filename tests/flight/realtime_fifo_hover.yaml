# A short real-time flight of the one-process-per-component stack at SCHED_FIFO (sim_multi_process_fifo):
# take off and hover with the plant on the wall clock. Without the privilege each process warns and runs
# with normal scheduling; the flight must hold either way. fly_realtime_composed_fifo flies it composed
# (--deploy sim_composed_fifo.yaml).
scenario:
  name: realtime_fifo_hover
  deployment: ../../deploy/deployments/sim_multi_process_fifo.yaml
  clock: realtime
  timeout_s: 120
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 5.0}
