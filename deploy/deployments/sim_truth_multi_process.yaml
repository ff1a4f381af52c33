# The control stack on perfect state, one process per component, lockstep; the plant starts last.
deployment:
  name: sim_truth_multi_process
processes:
  - {file: ../processes/stack/truth_state.yaml}
  - {file: ../processes/stack/position_controller.yaml}
  - {file: ../processes/stack/rate_controller.yaml}
  - {file: ../processes/stack/allocator.yaml}
  - {file: ../processes/stack/trajectory_service.yaml}
  - {file: ../processes/stack/plant.yaml, start: after_discovery}
