# Sec. V diagonal flight: 3 m across x and y at 1 m height, up to 2 m/s and 2.5 m/s^2 per axis (Fig. 6).
waypoints:                      # position: [x, y, z] in W (m); yaw (rad) optional, held otherwise
  - {position: [0.0, 0.0, 1.0]}
  - {position: [2.1213203435596424, 2.1213203435596424, 1.0]}
optimize: jerk                  # o of Eq. (23): velocity | acceleration | jerk | snap
limits: {velocity: 2.0, acceleration: 2.5}   # per axis x, y, z: m/s, m/s^2 (Eqs. 26-27)
