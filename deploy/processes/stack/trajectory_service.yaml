process:
  name: trajectory_service
components:
  - name: trajectory_service
    type: trajectory_service
    config:
      max_segments: 200
      geofence: {min: [-20, -20, 0], max: [20, 20, 10]}   # waypoints must lie inside (m)
