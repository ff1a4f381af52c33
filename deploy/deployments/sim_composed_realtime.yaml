# The whole stack composed in one process on the wall clock: the plant steps at 1 kHz with the latest
# rotor command, the rate loop runs on every IMU sample, the estimator reads each input on its own thread.
deployment:
  name: sim_composed_realtime
  clock: realtime
processes:
  - file: ../processes/sim_composed.yaml
