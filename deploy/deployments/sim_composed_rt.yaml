# deploy/deployments/sim_composed.yaml scheduled for latency (Linux): the composed stack at SCHED_FIFO
# priority 30, pinned to CPU 0, so that the recorder and the ground station (on the other CPU) never
# preempt the chain; measured in docs/BENCHMARKS.md. Without CAP_SYS_NICE (or root), or with fewer CPUs,
# the process warns and runs with normal scheduling / anywhere. For real-time flights only (scenario
# `mode: realtime`, e.g. deploy/scenarios/latency_serial.yaml): in lockstep the stack runs flat out and, at
# SCHED_FIFO, leaves other processes only the kernel's 5 % of that CPU.
deployment:
  name: sim_composed_rt
processes:
  - {file: ../processes/sim_composed.yaml, realtime_priority: 30, cpus: [0]}
