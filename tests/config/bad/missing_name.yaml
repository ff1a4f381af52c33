process:
  duration_s: 1
components:
  - name: a
    type: demo_source
