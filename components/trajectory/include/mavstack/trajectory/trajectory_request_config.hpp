#pragma once
// Strict loaders for trajectory requests (REQUEST.yaml of `mav traj plan`) and the service options.
#include "mavstack/trajectory/trajectory_request.hpp"

namespace mavstack::config {
class ConfigNode;
class ConfigError;
}  // namespace mavstack::config

namespace mavstack::trajectory {
/// Keys: waypoints [{position: [x, y, z] (m), yaw (rad), velocity, acceleration, jerk, snap:
/// [x, y, z] (m/s^n), each optional}], optimize (velocity|acceleration|jerk|snap, default jerk),
/// degree (default 10), limits {velocity, acceleration, jerk, snap} (each optional, > 0),
/// segment_times [M durations, s] (optional). @throws config::ConfigError at the offending key.
TrajectoryRequest load_trajectory_request(const config::ConfigNode& node);

/// Keys: max_segments (default 1000), geofence {min: [x, y, z], max: [x, y, z]} (m, required,
/// min < max), max_allocation_iterations (default 100). @throws config::ConfigError.
TrajectoryServiceConfig load_trajectory_service_config(const config::ConfigNode& node);

/// The rejection located in the request file: at rejection.key if that key exists, else at the
/// nearest existing parent.
config::ConfigError to_config_error(const config::ConfigNode& request_root, const Rejection& rejection);
}  // namespace mavstack::trajectory
