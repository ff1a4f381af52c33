#include "mavstack/allocation/allocation_setup.hpp"

#include <filesystem>
#include <stdexcept>

#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"

namespace mavstack::allocation {

AllocationSetup load_allocation_setup(const config::ConfigNode& root, GeometryRegistry* registry) {
  AllocationSetup setup;
  setup.vehicle = vehicle::load_vehicle_description(root);
  const config::ConfigNode allocation = root.child("allocation");
  const std::string& library = setup.vehicle.geometry_library;
  if (!library.empty()) {
    const std::string path =
        paths::resolve_plugin(library, std::filesystem::path(root.file()).parent_path().string());
    try {
      registry->load_library(path);
    } catch (const std::runtime_error& e) {
      allocation.check(false, "library", e.what());
    }
  }
  setup.geometry = registry->create({setup.vehicle, allocation});
  const int count = setup.geometry->rotor_count();
  setup.failed_rotors.assign(static_cast<std::size_t>(count), false);
  for (const int rotor : setup.vehicle.failed_rotors) {
    allocation.check(rotor >= 1 && rotor <= count, "failed_rotors",
                     "rotor " + std::to_string(rotor) + " does not exist: '" +
                         setup.vehicle.geometry + "' has rotors 1 to " + std::to_string(count));
    setup.failed_rotors[static_cast<std::size_t>(rotor - 1)] = true;
  }
  return setup;
}

AllocationSetup load_allocation_file(const std::string& path, GeometryRegistry* registry) {
  return load_allocation_setup(config::ConfigNode::load_file(path), registry);
}

AllocatorParameters allocator_parameters(const vehicle::VehicleDescription& vehicle) {
  return {vehicle::lumped_parameters(vehicle), vehicle.rotor_speed_min_rad_s,
          vehicle.rotor_speed_max_rad_s, vehicle.gravity_m_s2};
}

Allocator make_allocator(const AllocationSetup& setup) {
  Allocator allocator(*setup.geometry, allocator_parameters(setup.vehicle));
  allocator.set_failed_rotors(setup.failed_rotors);
  return allocator;
}

}  // namespace mavstack::allocation
