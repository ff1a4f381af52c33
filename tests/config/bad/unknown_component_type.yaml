process:
  name: p
components:
  - name: a
    type: demo_sourse
