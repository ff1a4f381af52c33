deployment:
  name: broken
processes:
  - file: long_monitor.yaml
  - file: broken_profile.yaml
