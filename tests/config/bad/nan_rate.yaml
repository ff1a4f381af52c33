process:
  name: p
components:
  - name: a
    type: demo_source
    config:
      rate_hz: .nan
