# Fails at start-up, after validation: its participant profile does not exist in the QoS file.
process:
  name: broken
  participant_profile: no_such_profile
components:
  - name: mon
    type: latency_monitor
