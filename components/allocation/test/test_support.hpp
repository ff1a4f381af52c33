#pragma once

#include <string>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"

namespace mavstack::allocation::test {

const std::string kVehiclesDir = paths::data_file("vehicles");

// A physical-form vehicle with FireFly constants and the given allocation section (its lines
// indented by two spaces). "allocation:" is line 12, so its first key is on line 13, column 3.
inline std::string vehicle_yaml(const std::string& allocation_lines) {
  return "name: test\n"
         "mass: 1.5\n"
         "inertia: [0.0347563, 0.0458929, 0.0977]\n"
         "arm_length: 0.215\n"
         "rotor:\n"
         "  force_constant: 8.54858e-06\n"
         "  moment_constant: 0.016\n"
         "  speed_min: 100\n"
         "  speed_max: 838\n"
         "  time_constant_up: 0.0125\n"
         "  time_constant_down: 0.025\n"
         "allocation:\n" +
         allocation_lines;
}

inline AllocationSetup setup_from(const std::string& yaml, GeometryRegistry* registry) {
  return load_allocation_setup(config::ConfigNode::load_string(yaml, "v.yaml"), registry);
}

inline GeometryRegistry builtin_registry() {
  GeometryRegistry registry;
  register_builtin_geometries(registry);
  return registry;
}

}  // namespace mavstack::allocation::test
