# config laid over config_file: an error in the overlay names this file, its line and the key.
process: {name: est}
components:
  - name: estimator
    type: estimator
    config_file: ../../../deploy/estimation/ekf.yaml
    config: {gate_chi3: 2}
