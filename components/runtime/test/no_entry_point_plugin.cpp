// A shared library that is not a component plugin: it lacks the entry point.
extern "C" __attribute__((visibility("default"))) int not_a_component_plugin() { return 0; }
