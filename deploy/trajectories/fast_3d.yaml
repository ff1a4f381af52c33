# Sec. V fast trajectory (Fig. 9): a 3-D loop up to 3.5 m/s per axis, acceleration and jerk limited.
waypoints:                      # position: [x, y, z] in W (m)
  - {position: [0.0, 0.0, 1.0]}
  - {position: [4.0, 0.0, 2.0]}
  - {position: [4.0, 4.0, 1.0]}
  - {position: [0.0, 4.0, 2.0]}
  - {position: [0.0, 0.0, 1.0]}
optimize: jerk
limits: {velocity: 3.5, acceleration: 5.0, jerk: 15.0}   # per axis: m/s, m/s^2, m/s^3
