# The whole stack, one process per component, lockstep; the plant starts once the others reported.
deployment:
  name: sim_multi_process
processes:
  - {file: ../processes/stack/estimator.yaml}
  - {file: ../processes/stack/position_controller.yaml}
  - {file: ../processes/stack/rate_controller.yaml}
  - {file: ../processes/stack/allocator.yaml}
  - {file: ../processes/stack/trajectory_service.yaml}
  - {file: ../processes/stack/plant_with_estimator.yaml, start: after_discovery}
