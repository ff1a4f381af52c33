#pragma once

#include <string>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/common/paths.hpp"

namespace mavstack::allocation::bench {

// The three FireFly cases of docs/BENCHMARKS.md (allocation): a feasible request (Eq. 17 only), a
// saturated one (yaw beyond reach at hover: the priority stages' linear programs), and hover with
// rotor 1 lost (five-rotor A^+, yaw one-sided, so also the saturated path).
struct Case {
  const char* name;
  Eigen::Vector4d u_i;
  bool rotor_1_failed;
};
inline const Case kCases[] = {
    {"feasible", Eigen::Vector4d(2.0, -1.5, 0.3, 9.81), false},
    {"saturated", Eigen::Vector4d(0.0, 0.0, 10.0, 9.81), false},
    {"failed_rotor", Eigen::Vector4d(0.0, 0.0, 0.0, 9.81), true},
};

inline Allocator firefly_allocator(bool rotor_1_failed) {
  GeometryRegistry registry;
  register_builtin_geometries(registry);
  const AllocationSetup setup = load_allocation_file(
      paths::data_file("vehicles/firefly.yaml"), &registry);
  Allocator allocator = make_allocator(setup);
  if (rotor_1_failed) {
    allocator.set_failed_rotors({true, false, false, false, false, false});
  }
  return allocator;
}

}  // namespace mavstack::allocation::bench
