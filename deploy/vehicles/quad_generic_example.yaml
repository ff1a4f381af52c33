# Example of geometry 'generic': a 0.34 m quadrotor in X layout whose rotors are listed
# explicitly instead of computed by a built-in layout. Body frame B: x forward, y left, z up.
# Keys not explained here are as in firefly.yaml.
name: quad_generic_example       # vehicle name, used in logs
mass: 1.0                        # m (kg)
inertia: [0.0082, 0.0082, 0.0148]  # [Ixx, Iyy, Izz] about the centre of mass in B (kg m^2)
arm_length: 0.17                 # l: centre to rotor hub (m)
gravity: 9.81                    # optional, default 9.81 (m/s^2)
rotor:
  force_constant: 8.54858e-06    # k_n (N s^2/rad^2)
  moment_constant: 0.016         # k_m (m)
  speed_min: 100                 # (rad/s)
  speed_max: 838                 # (rad/s)
  time_constant_up: 0.0125       # (s)
  time_constant_down: 0.025      # (s)
allocation:
  geometry: generic              # the layout is the rotor list below
  library: ""                    # optional shared library providing the geometry; empty = built-in
  rotors:                        # 1 to 8 rotors in motor index order
    # position: hub in B (m), here l/sqrt(2) = 0.1202 along x and y; spin: +1 CCW / -1 CW seen from above
    - {position: [0.1202, -0.1202, 0.0], spin: 1}    # 1: front right
    - {position: [-0.1202, 0.1202, 0.0], spin: 1}    # 2: rear left
    - {position: [0.1202, 0.1202, 0.0], spin: -1}    # 3: front left
    - {position: [-0.1202, -0.1202, 0.0], spin: -1}  # 4: rear right
