#include "mavstack/position_control/inversion_controller_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mavstack/config/config_node.hpp"

namespace mavstack::position_control {
namespace {
struct Problem {
  const char* key{nullptr};  // null: no problem
  const char* reason{nullptr};
};

bool poles_ok(const Eigen::Vector3d& p) { return p.allFinite() && (p.array() < 0.0).all(); }
bool jerk_fastest(const Eigen::Vector3d& p) {
  return std::abs(p[2]) >= std::abs(p[0]) && std::abs(p[2]) >= std::abs(p[1]);
}

// The one list of checks, shared by the loader (ConfigError at the key) and validate().
// Non-finite numbers never get here from YAML (ConfigNode rejects them) but can from code.
Problem first_problem(const InversionControllerConfig& c) {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto nonneg = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!poles_ok(c.poles_xy)) return {"poles_xy", "poles must be finite and < 0 (rad/s)"};
  if (!jerk_fastest(c.poles_xy)) return {"poles_xy", "the third (jerk-loop) pole must be the fastest"};
  if (!poles_ok(c.poles_z)) return {"poles_z", "poles must be finite and < 0 (rad/s)"};
  if (!jerk_fastest(c.poles_z)) return {"poles_z", "the third (jerk-loop) pole must be the fastest"};
  if (!nonneg(c.yaw_kp)) return {"yaw_kp", "must be >= 0"};
  if (!nonneg(c.yaw_ki)) return {"yaw_ki", "must be >= 0"};
  if (!nonneg(c.yaw_integral_max)) return {"yaw_integral_max", "must be >= 0"};
  if (!pos(c.gravity)) return {"gravity", "must be > 0"};
  if (!pos(c.thrust_min)) return {"thrust_min", "must be > 0"};
  if (!(pos(c.thrust_max) && c.thrust_max > c.thrust_min)) return {"thrust_max", "must be > thrust_min"};
  if (!pos(c.max_rate_xy)) return {"max_rate_xy", "must be > 0"};
  if (!pos(c.max_rate_z)) return {"max_rate_z", "must be > 0"};
  if (!nonneg(c.accel_filter_cutoff_hz)) return {"accel_filter_cutoff_hz", "must be >= 0 (0 disables the filter)"};
  if (!pos(c.max_state_gap_s)) return {"max_state_gap_s", "must be > 0"};
  if (!nonneg(c.fallback_level_gain)) return {"fallback_level_gain", "must be >= 0"};
  return {};
}
}  // namespace

void validate(const InversionControllerConfig& config) {
  const Problem p = first_problem(config);
  if (p.key != nullptr) throw std::invalid_argument(std::string(p.key) + ": " + p.reason);
}

InversionControllerConfig load_inversion_controller_config(const config::ConfigNode& node) {
  InversionControllerConfig c;
  node.reject_unknown_keys({"poles_xy", "poles_z", "yaw_kp", "yaw_ki", "yaw_integral_max", "yaw_feedforward",
                            "gravity", "thrust_min", "thrust_max", "max_rate_xy", "max_rate_z",
                            "accel_filter_cutoff_hz", "max_state_gap_s", "fallback_level_gain"});
  node.read_optional("poles_xy", &c.poles_xy);
  node.read_optional("poles_z", &c.poles_z);
  node.read_optional("yaw_kp", &c.yaw_kp);
  node.read_optional("yaw_ki", &c.yaw_ki);
  node.read_optional("yaw_integral_max", &c.yaw_integral_max);
  std::string ff;
  if (node.read_optional("yaw_feedforward", &ff)) {
    node.check(ff == "exact" || ff == "eq8", "yaw_feedforward", "expected 'exact' or 'eq8', got '" + ff + "'");
    c.yaw_feedforward = ff == "exact" ? YawFeedforward::kExact : YawFeedforward::kEq8;
  }
  node.read_optional("gravity", &c.gravity);
  node.read_optional("thrust_min", &c.thrust_min);
  node.read_optional("thrust_max", &c.thrust_max);
  node.read_optional("max_rate_xy", &c.max_rate_xy);
  node.read_optional("max_rate_z", &c.max_rate_z);
  node.read_optional("accel_filter_cutoff_hz", &c.accel_filter_cutoff_hz);
  node.read_optional("max_state_gap_s", &c.max_state_gap_s);
  node.read_optional("fallback_level_gain", &c.fallback_level_gain);
  const Problem p = first_problem(c);
  if (p.key != nullptr) node.check(false, p.key, p.reason);
  return c;
}

}  // namespace mavstack::position_control
