# The demo as a deployment: monitor and source in two processes; the source starts once the monitor is up.
deployment:
  name: demo_multi_process
  discovery_timeout_s: 20      # wait at most this long for the first processes' heartbeats (s)
processes:
  - file: ../processes/demo_monitor.yaml
    host: local                # `mav launch --host NAME` starts only that host's processes
    restart: never             # never | on-failure
  - file: ../processes/demo_source.yaml
    start: after_discovery     # immediately | after_discovery (after every immediate process reported)
