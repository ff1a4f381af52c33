// A shared library that is not a geometry plugin: it lacks the entry point.
extern "C" __attribute__((visibility("default"))) int not_a_geometry_plugin() { return 0; }
