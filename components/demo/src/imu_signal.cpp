#include "mavstack/demo/imu_signal.hpp"

#include <cmath>

namespace mavstack::demo {
ImuValue imu_signal(double t_s) {
  constexpr double kTwoPi = 6.283185307179586;
  ImuValue v;
  v.gyro_B = 0.5 * Eigen::Vector3d(std::sin(kTwoPi * 0.5 * t_s), std::sin(kTwoPi * 0.7 * t_s),
                                   std::sin(kTwoPi * 1.1 * t_s));
  v.accel_B = Eigen::Vector3d(0.0, 0.0, 9.81);
  return v;
}
}  // namespace mavstack::demo
