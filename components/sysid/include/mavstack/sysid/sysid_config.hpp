#pragma once
// Strict loader of the estimator options and the identified vehicle file writer.
#include <string>

#include "mavstack/sysid/sysid_estimator.hpp"

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config
namespace mavstack::vehicle {
struct VehicleDescription;
}  // namespace mavstack::vehicle

namespace mavstack::sysid {

/// Keys of SysidOptions (see deploy/sysid/sysid.yaml), every one optional with its default.
/// @throws config::ConfigError naming file, line, key path and reason.
SysidOptions load_sysid_options(const config::ConfigNode& node);

/// The vehicle in the lumped form of deploy/vehicles/firefly_lumped.yaml: `base`'s name (suffixed
/// "_identified"), arm length, gravity, rotor limits and timing, c_rpm and allocation, with
/// `lumped:` from `result` (each k with its std and convergence time as comments). A generic
/// layout's rotor list is copied; geometry `params` are not (VehicleDescription does not keep them).
/// Loadable by vehicle::load_vehicle_file.
std::string lumped_vehicle_yaml(const vehicle::VehicleDescription& base, const SysidResult& result,
                                const std::string& comment);

/// One line per parameter: "k_wx = 5.29e-05 +- 1.2e-08 (0.02 %), converged after 3.1 s".
std::string format_result(const SysidResult& result);

}  // namespace mavstack::sysid
