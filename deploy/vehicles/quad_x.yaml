# A 0.75 kg quadrotor in X layout (250-330 mm class). Values are illustrative, not identified:
# chosen so that hover needs about 610 rad/s of 1100 (thrust-to-weight about 3.3).
# Read by mavstack::vehicle::load_vehicle_file. Keys not explained here are as in firefly.yaml.
name: quad_x_example             # vehicle name, used in logs
mass: 0.75                       # m (kg)
inertia: [0.0045, 0.0045, 0.0080]  # [Ixx, Iyy, Izz] about the centre of mass in B (kg m^2)
arm_length: 0.165                # l: centre to rotor hub (m)
rotor:
  force_constant: 5.0e-06        # k_n (N s^2/rad^2)
  moment_constant: 0.015         # k_m (m)
  speed_min: 150                 # (rad/s)
  speed_max: 1100                # (rad/s)
  time_constant_up: 0.02         # (s)
  time_constant_down: 0.03       # (s)
allocation:
  geometry: quad_x               # rotor i at 45 + (i-1)*90 deg: 1 front left (CCW), 2 rear left (CW),
                                 # 3 rear right (CCW), 4 front right (CW)
