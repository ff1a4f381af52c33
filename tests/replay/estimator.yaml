# The estimator alone, with the stack's config (as deploy/processes/stack/estimator.yaml), for re-running
# it on replayed imu and pose (tests/replay/replay_estimator.sh).
process:
  name: replay_estimator
components:
  - name: estimator
    type: estimator
    config_file: ../../deploy/estimation/ekf.yaml
