# Fixed segment times (no time allocation), minimum snap at degree 7, with a velocity imposed at the
# second waypoint (Eq. 24).
waypoints:                      # position (m); velocity (m/s), optional fixed derivative
  - {position: [0.0, 0.0, 1.0]}
  - {position: [1.0, 0.5, 1.2], velocity: [0.8, 0.0, 0.0]}
  - {position: [2.0, 0.0, 1.0]}
  - {position: [3.0, 1.0, 1.5], yaw: 0.5}
optimize: snap
degree: 7                       # the minimum for 4 waypoints
segment_times: [1.0, 1.5, 2.0]  # s, one per segment
