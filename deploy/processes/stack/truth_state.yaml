process:
  name: truth_state
components:
  - {name: state, type: truth_state}
