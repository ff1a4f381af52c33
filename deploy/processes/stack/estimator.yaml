process:
  name: estimator
components:
  - name: estimator
    type: estimator
    config_file: ../../estimation/ekf.yaml
