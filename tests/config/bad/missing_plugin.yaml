process:
  name: p
  plugins: [libno_such_component.so]
components:
  - {name: a, type: demo_source}
