# deploy/deployments/sim_composed.yaml scheduled for latency (Linux): the composed stack at SCHED_FIFO
# priority 30, so that the recorder and the ground station never preempt the chain. Not pinned: on one CPU
# its plant, its DDS threads and the deferred writes to other processes queue behind each other (measured
# in docs/BENCHMARKS.md: p99 35-37 us pinned against 28-34 us not; max under 0.6 ms against up to 34 ms
# with normal scheduling). Without CAP_SYS_NICE (or root) the process warns and runs with normal
# scheduling. For real-time flights only (scenario `clock: realtime`, e.g. deploy/scenarios/latency_serial.yaml):
# in lockstep the stack runs flat out and, at SCHED_FIFO, leaves other processes only the kernel's 5 %.
deployment:
  name: sim_composed_fifo
processes:
  - {file: ../processes/sim_composed.yaml, realtime_priority: 30}
