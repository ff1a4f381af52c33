process:
  name: estimator
components:
  - name: estimator
    type: estimator
    config_file: ../../estimation/ekf.yaml
    config:
      ordered_inputs: true   # imu and pose in the plant's write order: lockstep flies the same flight as
                             # composed; mav fly sets false for real-time scenarios (lower latency)
