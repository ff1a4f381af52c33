# deploy/deployments/sim_multi_process.yaml scheduled for latency (Linux): the control chain's processes
# at SCHED_FIFO priority 30 and pinned, estimator and outer loop on CPU 1, plant, rate loop and allocator
# on CPU 0: the recorder, the ground station and builds never preempt the chain, and pinned the stack
# needs less CPU (docs/BENCHMARKS.md). One priority for all: different FIFO priorities along the chain cost more CPU and
# latency (measured: docs/BENCHMARKS.md; probably Fast DDS's shared-memory locks spinning). Without
# CAP_SYS_NICE (or root), or with fewer CPUs, each process warns and runs with normal scheduling / anywhere.
# For real-time flights (scenario `clock: realtime`, e.g. deploy/scenarios/latency_serial.yaml): in lockstep
# the chain runs flat out and, at SCHED_FIFO, leaves other processes only the kernel's 5 % of these CPUs.
deployment:
  name: sim_multi_process_fifo
processes:
  - {file: ../processes/stack/estimator.yaml, realtime_priority: 30, cpus: [1]}
  - {file: ../processes/stack/position_controller.yaml, realtime_priority: 30, cpus: [1]}
  - {file: ../processes/stack/rate_controller.yaml, realtime_priority: 30, cpus: [0]}
  - {file: ../processes/stack/allocator.yaml, realtime_priority: 30, cpus: [0]}
  - {file: ../processes/stack/trajectory_service.yaml}
  - {file: ../processes/stack/plant_with_estimator.yaml, start: after_discovery, realtime_priority: 30, cpus: [0]}
