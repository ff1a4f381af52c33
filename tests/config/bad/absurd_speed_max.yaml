name: absurd
mass: 1.5
inertia: [0.0347563, 0.0458929, 0.0977]
arm_length: 0.215
rotor:
  force_constant: 8.54858e-06
  moment_constant: 0.016
  speed_min: 100
  speed_max: 1e300
  time_constant_up: 0.0125
  time_constant_down: 0.025
allocation:
  geometry: hexa_x
