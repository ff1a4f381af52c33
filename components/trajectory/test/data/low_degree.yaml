waypoints:
  - {position: [0.0, 0.0, 1.0]}
  - {position: [1.0, 0.0, 1.0]}
degree: 8
segment_times: [1.0]
