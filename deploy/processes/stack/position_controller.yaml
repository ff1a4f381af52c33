process:
  name: position_controller
components:
  - name: position_controller
    type: position_controller
    config_file: ../../control/position_control.yaml
