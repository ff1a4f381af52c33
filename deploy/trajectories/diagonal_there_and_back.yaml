# Sec. V diagonal flight (Fig. 6): 3 m across x and y at 1 m height and back, up to 2 m/s and 2.5 m/s^2
# per axis, at rest at the far corner.
waypoints:
  - {position: [0.0, 0.0, 1.0]}
  - {position: [2.1213203435596424, 2.1213203435596424, 1.0], velocity: [0.0, 0.0, 0.0]}
  - {position: [0.0, 0.0, 1.0]}
optimize: jerk
limits: {velocity: 2.0, acceleration: 2.5}
