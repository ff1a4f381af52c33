#pragma once
// Deterministic synthetic IMU signal for the demo source: a slow rotation about each axis and gravity
// on z_B. A stand-in for the plant, used only to show and measure messages flowing.
#include <Eigen/Core>

namespace mavstack::demo {
struct ImuValue {
  Eigen::Vector3d gyro_B;   // rad/s
  Eigen::Vector3d accel_B;  // m/s^2
};

/// The signal at time t (s): gyro_i = 0.5 sin(2 pi f_i t) with f = 0.5, 0.7, 1.1 Hz; accel = [0, 0, 9.81].
ImuValue imu_signal(double t_s);
}  // namespace mavstack::demo
