# The real-time flight of the kill tests (tests/flight/check_kill.py): the one-process-per-component stack
# (sim_multi_process_fifo: SCHED_FIFO where permitted) takes off, hovers, flies the diagonal there and
# back and lands, with the plant on the wall clock. A component is killed -9 once during the hover and
# once in the middle of the diagonal; mav launch respawns it.
scenario:
  name: realtime_kill
  deployment: ../../deploy/deployments/sim_multi_process_fifo.yaml
  clock: realtime
  timeout_s: 120
phases:
  - {name: takeoff, trajectory: ../../deploy/trajectories/takeoff.yaml, settle_s: 1.0}
  - {name: hover, hover_s: 4.0}
  - {name: diagonal, trajectory: ../../deploy/trajectories/diagonal_there_and_back.yaml, settle_s: 1.0}
  - {name: land, trajectory: ../../deploy/trajectories/land.yaml, settle_s: 1.0}
