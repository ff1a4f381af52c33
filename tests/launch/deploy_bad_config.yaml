deployment:
  name: bad
processes:
  - file: ../config/bad/nan_rate.yaml
