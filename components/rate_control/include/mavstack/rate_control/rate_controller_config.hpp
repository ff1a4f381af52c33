#pragma once
// Configuration of the body-rate loop (Sec. III-C); see deploy/control/rate_control.yaml.
#include <Eigen/Core>

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config

namespace mavstack::rate_control {

struct RateControllerConfig {
  Eigen::Vector3d k_w{20.0, 20.0, 8.0};  // K_w per axis (1/s), each > 0
  double command_timeout_s{0.05};         // older commands are not used (s), > 0
  double fallback_thrust{9.81};           // T while the command is stale: hover, g (m/s^2), > 0
  double fallback_level_gain{2.0};        // stale: tilt error -> roll/pitch rate (1/s), >= 0
  double fallback_max_rate{1.0};          // stale: |(w_x, w_y)| limit of the levelling (rad/s), > 0
};

/// Strict loader: unknown keys are errors; every key optional with the default above.
/// @throws config::ConfigError naming file, line and key path.
RateControllerConfig load_rate_controller_config(const config::ConfigNode& node);

/// @throws std::invalid_argument naming the first invalid field; also used by the constructors.
void validate(const RateControllerConfig& config);

}  // namespace mavstack::rate_control
