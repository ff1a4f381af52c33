process:
  name: p
  domain_id: seven
components:
  - name: a
    type: demo_source
