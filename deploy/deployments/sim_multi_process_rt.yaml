# deploy/deployments/sim_multi_process.yaml with the control chain at SCHED_FIFO priorities (Linux; needs
# CAP_SYS_NICE or root, else each process warns and runs with normal scheduling). Priorities follow the
# chain plant IMU -> estimator -> controller -> rate loop -> allocator: when one sample wakes several
# processes on 2 cores (the estimator's state reaches the controller and the rate loop), the stage nearer
# the start of the chain runs first; the recorder, the ground station and builds never preempt the chain.
deployment:
  name: sim_multi_process_rt
processes:
  - {file: ../processes/stack/estimator.yaml, realtime_priority: 30}
  - {file: ../processes/stack/position_controller.yaml, realtime_priority: 30}
  - {file: ../processes/stack/rate_controller.yaml, realtime_priority: 30}
  - {file: ../processes/stack/allocator.yaml, realtime_priority: 30}
  - {file: ../processes/stack/trajectory_service.yaml}
  - {file: ../processes/stack/plant_with_estimator.yaml, start: after_discovery, realtime_priority: 30}
