# Take off from the ground at the origin to hover at 1 m.
waypoints:
  - {position: [0.0, 0.0, 0.0]}
  - {position: [0.0, 0.0, 1.0]}
optimize: jerk
limits: {velocity: 1.0, acceleration: 1.5}   # m/s, m/s^2 per axis
