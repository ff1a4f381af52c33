# AscTec FireFly hexacopter; physical values from RotorS (firefly.xacro).
# Read by mavstack::vehicle::load_vehicle_file. Body frame B: x forward, y left, z up.
name: hexa_plus_example        # the FireFly with its rotors in the plus layout (rotor 1 ahead)
mass: 1.5                        # m: total mass including battery (kg)
inertia: [0.0347563, 0.0458929, 0.0977]  # about the centre of mass in B: [Ixx, Iyy, Izz] or a 3x3 matrix (kg m^2)
arm_length: 0.215                # l: distance from the centre to each rotor hub, Eq. 16 (m)
rotor:
  force_constant: 8.54858e-06    # k_n: thrust F = k_n n^2 (N s^2/rad^2)
  moment_constant: 0.016         # k_m: drag torque M = k_m F (m)
  speed_min: 100                 # lowest commanded speed n, idle while armed (rad/s)
  speed_max: 838                 # highest speed n (rad/s)
  time_constant_up: 0.0125       # motor first-order lag while speeding up (s)
  time_constant_down: 0.025      # motor first-order lag while slowing down (s)
  speed_unit_rpm: 50.75          # c_rpm of Eq. 19: one motor-command unit in rpm (optional, default 50.75)
allocation:
  geometry: hexa_plus            # rotor i at (i-1)*60 deg
  failed_rotors: []              # rotors known to be lost, numbered from 1 (optional, default none)
