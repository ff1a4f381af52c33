#include "mavstack/rate_control/rate_controller.hpp"

#include <cmath>

namespace mavstack::rate_control {

RateController::RateController(const RateControllerConfig& config)
    : k_w_(config.k_w), fallback_thrust_(config.fallback_thrust) {
  validate(config);
}

RateOutput RateController::update(const RateCommand& command, const Eigen::Vector3d& w_meas_B) const {
  RateOutput out;
  if (command.w_cmd_B.allFinite() && w_meas_B.allFinite()) {
    out.w_dot_cmd_B = k_w_.cwiseProduct(command.w_cmd_B - w_meas_B);  // Sec. III-C, per axis
  } else {
    out.fallback = true;  // w_dot = 0: hold the current rates rather than act on NaN
  }
  if (std::isfinite(command.thrust)) {
    out.thrust = command.thrust;
  } else {
    out.thrust = fallback_thrust_;
    out.fallback = true;
  }
  return out;
}

}  // namespace mavstack::rate_control
