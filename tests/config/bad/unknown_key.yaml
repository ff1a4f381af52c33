process:
  name: p
  duraton_s: 3
components:
  - name: a
    type: demo_source
