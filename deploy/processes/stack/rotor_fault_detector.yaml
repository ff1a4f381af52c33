# The rotor fault detector (components/fault_detection) for the simulated FireFly in a process of its own:
# imu, rotor_speeds, rotor_command in, rotor_failures out. Not part of the lockstep chain.
process:
  name: rotor_fault_detector
components:
  - name: rotor_fault_detector
    type: rotor_fault_detector
    config:
      vehicle: ../../vehicles/firefly.yaml
