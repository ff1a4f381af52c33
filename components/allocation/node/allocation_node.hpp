#pragma once
#include <memory>
#include <string>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::allocation {
/// Config of component "allocator": the vehicle file (geometry, limits, k of Eq. 18), relative to the
/// file that names it. Loading it loads the geometry plugin, so a bad vehicle fails before DDS starts.
struct AllocationNodeConfig {
  std::string vehicle_file;
  AllocationSetup setup;
};
AllocationNodeConfig load_allocation_node_config(const config::ConfigNode& node);

/// Component "allocator": DDS wrapper around Allocator (Eq. 17).
///   reads:  angular_accel_thrust (msg::AngularAccelThrust), rotor_failures (msg::RotorFailureSet, latched)
///   writes: rotor_command (msg::RotorCommand)
/// One allocation per angular_accel_thrust sample on that reader's thread (the only caller of the core);
/// a failure set is handed over and applied before the next allocation (A^+ recomputed once).
std::unique_ptr<runtime::Component> make_allocation_node(const runtime::ComponentContext& context,
                                                         const AllocationNodeConfig& config);
}  // namespace mavstack::allocation
