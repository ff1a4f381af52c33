#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mavstack/allocation/allocator.hpp"
#include "mavstack/allocation/geometry.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config

namespace mavstack::allocation {

/// A vehicle file's allocation part, loaded and validated at start-up. The geometry is shared
/// so that the simulator can take rotor positions and spins from the same object.
struct AllocationSetup {
  vehicle::VehicleDescription vehicle;
  std::shared_ptr<const Geometry> geometry;
  std::vector<bool> failed_rotors;  // from allocation.failed_rotors; index i is rotor i + 1
};

/// Reads `root` (a whole vehicle file) with vehicle::load_vehicle_description, loads
/// allocation.library into `registry` (found as paths::resolve_plugin says: a bare file name in
/// $MAVSTACK_PLUGIN_PATH, else, as any relative path, relative to the file's folder),
/// creates the geometry and checks allocation.failed_rotors against its rotor count.
/// @throws config::ConfigError naming file, line, column and key (also for plugin load errors,
/// located at allocation.library, with the library's file and dlerror() in the reason).
AllocationSetup load_allocation_setup(const config::ConfigNode& root, GeometryRegistry* registry);

/// load_allocation_setup for a file. @throws config::ConfigError.
AllocationSetup load_allocation_file(const std::string& path, GeometryRegistry* registry);

/// Eq. (17)'s parameters of a vehicle: k from vehicle::lumped_parameters, rotor speed limits,
/// hover thrust g.
AllocatorParameters allocator_parameters(const vehicle::VehicleDescription& vehicle);

/// An allocator for the setup's geometry with its failed rotors already removed.
Allocator make_allocator(const AllocationSetup& setup);

}  // namespace mavstack::allocation
