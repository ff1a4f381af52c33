#pragma once
// Configuration of the inversion-based outer loop (Sec. III-B); see deploy/control/position_control.yaml.
#include <Eigen/Core>

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config

namespace mavstack::position_control {

/// How the yaw-rate feed-forward is computed.
enum class YawFeedforward {
  kExact,  // exact for yaw = heading of x_B: w_z = (dpsi x_B.x_C + w_y z_B.y_C) / (y_B.y_C)
  kEq8,    // Eq. (8) as printed: w_z = dpsi (z_W.z_B); exact only while roll and w_y are zero
};

struct InversionControllerConfig {
  // Closed-loop poles per axis (rad/s), [position, position, jerk loop]; see design_axis_gains().
  Eigen::Vector3d poles_xy{-2.0, -3.0, -8.0};
  Eigen::Vector3d poles_z{-2.5, -3.5, -8.0};
  double yaw_kp{2.0};              // yaw error -> w_z (1/s), >= 0
  double yaw_ki{0.0};              // yaw error integral -> w_z (1/s^2), >= 0; 0 disables
  double yaw_integral_max{0.3};    // anti-windup: |yaw_ki * integral| <= this (rad/s), >= 0
  YawFeedforward yaw_feedforward{YawFeedforward::kExact};
  double gravity{9.81};            // g (m/s^2), > 0
  double thrust_min{2.0};          // T clamp (m/s^2), > 0: keeps the division of Eq. (14) safe
  double thrust_max{18.0};         // T clamp (m/s^2), > thrust_min
  double max_rate_xy{4.0};         // |(w_x, w_y)| limit (rad/s), > 0
  double max_rate_z{2.0};          // |w_z| limit (rad/s), > 0
  double accel_filter_cutoff_hz{30.0};  // first-order low-pass on measured a (Hz), >= 0; 0 = off
  double max_state_gap_s{0.05};    // larger stamp steps (or any backwards step) -> fallback (s), > 0
  double fallback_level_gain{2.0}; // fallback: tilt error -> roll/pitch rate (1/s), >= 0
};

/// Strict loader: unknown keys are errors; every key optional with the default above.
/// @throws config::ConfigError naming file, line and key path.
InversionControllerConfig load_inversion_controller_config(const config::ConfigNode& node);

/// @throws std::invalid_argument naming the first invalid field; also used by the constructor.
void validate(const InversionControllerConfig& config);

}  // namespace mavstack::position_control
