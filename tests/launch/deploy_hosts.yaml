deployment:
  name: hosts
processes:
  - file: long_monitor.yaml
    host: ground
  - file: ../../deploy/processes/demo_monitor.yaml
    host: vehicle
