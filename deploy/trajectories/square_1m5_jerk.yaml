# Sec. V, Figs. 7-8: 1.5 m x 1.5 m square at 1 m, start and end at (0, 0) at rest, the three other
# corners passed without stopping; optimized for jerk (compare square_1m5_*.yaml).
waypoints:                      # position: [x, y, z] in W (m)
  - {position: [0.0, 0.0, 1.0]}
  - {position: [1.5, 0.0, 1.0]}
  - {position: [1.5, 1.5, 1.0]}
  - {position: [0.0, 1.5, 1.0]}
  - {position: [0.0, 0.0, 1.0]}
optimize: jerk                    # o of Eq. (23)
degree: 10                      # D, polynomial degree per segment
limits: {velocity: 2.0, acceleration: 2.5}   # per axis: m/s, m/s^2
