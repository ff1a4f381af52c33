#include "mavstack/trajectory/trajectory_request_config.hpp"

#include <cmath>
#include <string>

#include "mavstack/config/config_node.hpp"

namespace mavstack::trajectory {
namespace {
constexpr const char* kDerivativeKeys[4] = {"velocity", "acceleration", "jerk", "snap"};

Objective parse_objective(const config::ConfigNode& node) {
  const std::string s = node.as<std::string>();
  if (s == "velocity") return Objective::kVelocity;
  if (s == "acceleration") return Objective::kAcceleration;
  if (s == "jerk") return Objective::kJerk;
  if (s == "snap") return Objective::kSnap;
  node.fail("unknown objective '" + s + "' (known: velocity, acceleration, jerk, snap)");
}

// Walks "a.b[2].c" from `at` as far as the file has it; the error sits at the deepest node found.
config::ConfigError locate(const config::ConfigNode& at, const std::string& path, std::size_t i,
                           const Rejection& rejection) {
  while (i < path.size() && path[i] == '.') ++i;
  if (i < path.size() && path[i] == '[') {
    const std::size_t close = path.find(']', i);
    const std::size_t index = std::stoul(path.substr(i + 1, close - i - 1));
    if (at.is_sequence() && index < at.size()) return locate(at.at(index), path, close + 1, rejection);
  } else if (i < path.size()) {
    const std::size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (at.has(key)) return locate(at.child(key), path, end == std::string::npos ? path.size() : end, rejection);
  }
  return config::ConfigError(at.file(), at.line(), at.column(), rejection.key, rejection.reason);
}
}  // namespace

TrajectoryRequest load_trajectory_request(const config::ConfigNode& node) {
  TrajectoryRequest r;
  node.reject_unknown_keys({"waypoints", "optimize", "degree", "limits", "segment_times"});
  const config::ConfigNode wps = node.child("waypoints");
  if (!wps.is_sequence()) wps.fail("expected a list of waypoints");
  for (std::size_t k = 0; k < wps.size(); ++k) {
    const config::ConfigNode w = wps.at(k);
    w.reject_unknown_keys({"position", "yaw", "velocity", "acceleration", "jerk", "snap"});
    WaypointRequest wr;
    wr.position_W = w.read_required<Eigen::Vector3d>("position");
    double yaw = 0.0;
    if (w.read_optional("yaw", &yaw)) wr.yaw = yaw;
    for (int n = 0; n < 4; ++n) {
      Eigen::Vector3d d;
      if (w.read_optional(kDerivativeKeys[n], &d)) wr.derivatives_W[static_cast<std::size_t>(n)] = d;
    }
    r.waypoints.push_back(wr);
  }
  if (node.has("optimize")) r.optimize = parse_objective(node.child("optimize"));
  node.read_optional("degree", &r.degree);
  if (node.has("limits")) {
    const config::ConfigNode l = node.child("limits");
    l.reject_unknown_keys({"velocity", "acceleration", "jerk", "snap"});
    for (int n = 0; n < 4; ++n) {
      double v = 0.0;
      if (l.read_optional(kDerivativeKeys[n], &v)) {
        l.check(v > 0.0, kDerivativeKeys[n], "must be > 0");
        r.limits.max[static_cast<std::size_t>(n)] = v;
      }
    }
  }
  node.read_optional("segment_times", &r.segment_times_s);
  return r;
}

TrajectoryServiceConfig load_trajectory_service_config(const config::ConfigNode& node) {
  TrajectoryServiceConfig c;
  node.reject_unknown_keys({"max_segments", "geofence", "max_allocation_iterations"});
  int max_segments = static_cast<int>(c.max_segments);
  node.read_optional("max_segments", &max_segments);
  node.check(max_segments > 0, "max_segments", "must be > 0");
  c.max_segments = static_cast<std::size_t>(max_segments);
  const config::ConfigNode fence = node.child("geofence");
  fence.reject_unknown_keys({"min", "max"});
  c.geofence_min_W = fence.read_required<Eigen::Vector3d>("min");
  c.geofence_max_W = fence.read_required<Eigen::Vector3d>("max");
  fence.check((c.geofence_min_W.array() < c.geofence_max_W.array()).all(), "max", "must exceed min on every axis");
  node.read_optional("max_allocation_iterations", &c.max_allocation_iterations);
  node.check(c.max_allocation_iterations > 0, "max_allocation_iterations", "must be > 0");
  return c;
}

config::ConfigError to_config_error(const config::ConfigNode& request_root, const Rejection& rejection) {
  return locate(request_root, rejection.key, 0, rejection);
}
}  // namespace mavstack::trajectory
