# A 2.5 kg octocopter in X layout with FireFly-size rotors. Values are illustrative, not identified:
# hover needs about 600 rad/s of 838 (thrust-to-weight about 2).
# Read by mavstack::vehicle::load_vehicle_file. Keys not explained here are as in firefly.yaml.
name: octo_x_example             # vehicle name, used in logs
mass: 2.5                        # m (kg)
inertia: [0.07, 0.07, 0.13]      # [Ixx, Iyy, Izz] about the centre of mass in B (kg m^2)
arm_length: 0.30                 # l: centre to rotor hub (m)
rotor:
  force_constant: 8.54858e-06    # k_n (N s^2/rad^2)
  moment_constant: 0.016         # k_m (m)
  speed_min: 100                 # (rad/s)
  speed_max: 838                 # (rad/s)
  time_constant_up: 0.0125       # (s)
  time_constant_down: 0.025      # (s)
allocation:
  geometry: octo_x               # rotor i at 22.5 + (i-1)*45 deg, odd rotors CCW, even rotors CW
