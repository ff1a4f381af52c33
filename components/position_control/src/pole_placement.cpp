#include "mavstack/position_control/pole_placement.hpp"

#include <cmath>
#include <stdexcept>

namespace mavstack::position_control {

AxisGains design_axis_gains(const Eigen::Vector3d& poles) {
  if (!(poles.allFinite() && (poles.array() < 0.0).all())) {
    throw std::invalid_argument("poles must be finite and < 0");
  }
  if (std::abs(poles[2]) < std::abs(poles[0]) || std::abs(poles[2]) < std::abs(poles[1])) {
    throw std::invalid_argument("the third (jerk-loop) pole must be the fastest");
  }
  const double kp = poles[0] * poles[1];
  const double kv = -(poles[0] + poles[1]);
  const double ka = -poles[2];
  AxisGains k;
  k << kp, kv, 0.0,                        // u_a: Eqs. (11)-(12), realized by the thrust
      ka * kp, kp + ka * kv, kv + ka;      // u_j = d(u_a)/dt + ka (u_a - a)
  return k;
}

}  // namespace mavstack::position_control
