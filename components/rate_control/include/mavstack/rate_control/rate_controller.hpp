#pragma once
// Body-rate loop of Sec. III-C. Pure C++/Eigen.
#include <Eigen/Core>

#include "mavstack/rate_control/rate_controller_config.hpp"

namespace mavstack::rate_control {

struct RateCommand {
  Eigen::Vector3d w_cmd_B{Eigen::Vector3d::Zero()};  // commanded body rates (rad/s)
  double thrust{0.0};                                // T: mass-normalized collective thrust along z_B (m/s^2)
};

struct RateOutput {                                      // u_i of Sec. III-C
  Eigen::Vector3d w_dot_cmd_B{Eigen::Vector3d::Zero()};  // commanded angular acceleration (rad/s^2)
  double thrust{0.0};                                    // passed through (m/s^2)
  bool fallback{false};  // an input was not finite: w_dot = 0 and/or T = fallback_thrust
};

/// Proportional body-rate loop, dw/dt_cmd = K_w (w_cmd - w_meas) per axis (Sec. III-C).
/// A non-finite w_cmd or w_meas gives w_dot = 0 (hold the current rates), a non-finite thrust
/// gives fallback_thrust; both set `fallback`. Never throws, never returns non-finite values.
class RateController {
 public:
  /// @throws std::invalid_argument if a gain is not finite and positive (see validate()).
  explicit RateController(const RateControllerConfig& config);

  RateOutput update(const RateCommand& command, const Eigen::Vector3d& w_meas_B) const;

  const Eigen::Vector3d& gains() const { return k_w_; }

 private:
  Eigen::Vector3d k_w_;       // per-axis gains (1/s)
  double fallback_thrust_;    // m/s^2
};

}  // namespace mavstack::rate_control
