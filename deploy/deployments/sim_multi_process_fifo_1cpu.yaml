# deploy/deployments/sim_multi_process.yaml with the whole control chain on one CPU (Linux): plant,
# estimator, outer loop, rate loop and allocator at SCHED_FIFO priority 30, all pinned to CPU 1; CPU 0 is
# left to the trajectory service, the ground station, a recorder and everything else. On both VMs measured a DDS hop
# between processes on one CPU costs less than one that wakes the other CPU (bare Fast DDS ring,
# docs/BENCHMARKS.md). Unrecorded, the loop was faster than sim_multi_process_fifo's on the VM of 2026-12-15
# and about as fast on that of 2026-12-22, with the least CPU on both; with a recorder it is slower (the
# chain's UDP sends to the recorder all queue on this one CPU).
# Without CAP_SYS_NICE (or root), or with one CPU only, each process warns and runs with normal scheduling /
# anywhere. For real-time flights only (scenario `clock: realtime`, e.g. deploy/scenarios/latency_serial.yaml):
# in lockstep the chain runs flat out and, at SCHED_FIFO, leaves other processes 5 % of that CPU.
deployment:
  name: sim_multi_process_fifo_1cpu
processes:
  - {file: ../processes/stack/estimator.yaml, realtime_priority: 30, cpus: [1]}
  - {file: ../processes/stack/position_controller.yaml, realtime_priority: 30, cpus: [1]}
  - {file: ../processes/stack/rate_controller.yaml, realtime_priority: 30, cpus: [1]}
  - {file: ../processes/stack/allocator.yaml, realtime_priority: 30, cpus: [1]}
  - {file: ../processes/stack/trajectory_service.yaml}
  - {file: ../processes/stack/plant_with_estimator.yaml, start: after_discovery, realtime_priority: 30, cpus: [1]}
