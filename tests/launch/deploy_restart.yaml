deployment:
  name: restart
processes:
  - file: long_monitor.yaml
    restart: on-failure
    max_restarts: 2
