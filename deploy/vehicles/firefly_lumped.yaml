# AscTec FireFly described by the lumped parameters identified in flight (Sec. III-D, Eq. 18)
# instead of mass, inertia and rotor constants. Rotor limits and timing as in firefly.yaml.
# Read by mavstack::vehicle::load_vehicle_file. Keys not explained here are as in firefly.yaml.
name: firefly_lumped             # vehicle name, used in logs
arm_length: 0.215                # l (m): not needed by built-in layouts, kept for the record
lumped:                          # u_i = diag(k) A n^2, n in rad/s (Eq. 18); replaces mass, inertia,
                                 # rotor.force_constant and rotor.moment_constant
  k_wx: 5.5e-05                  # roll: l k_n / Ixx (rad/s^2 per rad^2/s^2)
  k_wy: 4.5e-05                  # pitch: l k_n / Iyy (rad/s^2 per rad^2/s^2)
  k_wz: 2.5e-06                  # yaw: k_n k_m / Izz (rad/s^2 per rad^2/s^2)
  k_T: 6.7e-06                   # thrust: k_n / m (m/s^2 per rad^2/s^2)
rotor:
  speed_min: 100                 # (rad/s)
  speed_max: 838                 # (rad/s)
  time_constant_up: 0.0125       # (s)
  time_constant_down: 0.025      # (s)
allocation:
  geometry: hexa_x               # rotor i at 30 + (i-1)*60 deg (Eq. 15)
