process:
  name: rate_controller
components:
  - name: rate_controller
    type: rate_controller
    config:
      controller_file: ../../control/rate_control.yaml
