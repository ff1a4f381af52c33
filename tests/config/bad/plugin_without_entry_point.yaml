process:
  name: p
  plugins: [libruntime_test_no_entry_point_plugin.so]
components:
  - {name: a, type: demo_source}
