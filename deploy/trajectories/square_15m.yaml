# Sec. V outdoors: 15 m x 15 m square at 4 m height, up to 4 m/s, facing along each edge.
waypoints:                      # position: [x, y, z] in W (m); yaw (rad)
  - {position: [0.0, 0.0, 4.0], yaw: 0.0}
  - {position: [15.0, 0.0, 4.0], yaw: 1.5707963267948966}
  - {position: [15.0, 15.0, 4.0], yaw: 3.141592653589793}
  - {position: [0.0, 15.0, 4.0], yaw: -1.5707963267948966}   # -pi/2 after pi: +pi/2 the short way
  - {position: [0.0, 0.0, 4.0], yaw: 0.0}
optimize: jerk
limits: {velocity: 4.0, acceleration: 2.5}   # per axis: m/s, m/s^2
