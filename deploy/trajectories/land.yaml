# Descend from hover at 1 m to the ground at the origin.
waypoints:
  - {position: [0.0, 0.0, 1.0]}
  - {position: [0.0, 0.0, 0.0]}
optimize: jerk
limits: {velocity: 0.5, acceleration: 1.0}   # m/s, m/s^2 per axis
