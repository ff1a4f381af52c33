#include <gtest/gtest.h>

#include "rate_control_conversions.hpp"

namespace mavstack::rate_control {
namespace {
// The estimator's gyro bias is subtracted from the raw gyro once the estimator is initialized.
TEST(RateControlConversions, GyroBiasIsRemovedOnlyWhenKnown) {
  msg::ImuSample imu;
  imu.gyro_B({0.5, -0.25, 1.0});
  msg::VehicleState s;
  s.gyro_bias_B({0.125, 0.25, -0.5});
  s.status_flags(msg::STATE_OK);
  EXPECT_EQ(corrected_rates(imu, estimator_terms(s)), Eigen::Vector3d(0.375, -0.5, 1.5));
  s.status_flags(msg::STATE_INITIALIZING);
  EXPECT_EQ(corrected_rates(imu, estimator_terms(s)), Eigen::Vector3d(0.5, -0.25, 1.0));
  EXPECT_EQ(corrected_rates(imu, EstimatorTerms{}), Eigen::Vector3d(0.5, -0.25, 1.0));
}

// Command stamp and values reach the watchdog; the output carries the IMU stamp and the fallback flag.
TEST(RateControlConversions, StampsValuesAndFallbackFlag) {
  msg::RateThrustCommand c;
  c.header().stamp_ns(777);
  c.w_cmd_B({1, 2, 3});
  c.thrust_m_s2(9.0);
  const StampedRateCommand sc = to_core(c);
  EXPECT_TRUE(sc.present);
  EXPECT_EQ(sc.stamp_ns, 777u);
  EXPECT_EQ(sc.command.w_cmd_B, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(sc.command.thrust, 9.0);
  RateOutput out;
  out.w_dot_cmd_B = Eigen::Vector3d(4, 5, 6);
  out.thrust = 8.0;
  msg::StampHeader h;
  h.stamp_ns(1234);
  const msg::AngularAccelThrust m = to_msg(out, h, true);
  EXPECT_EQ(m.header().stamp_ns(), 1234u);
  EXPECT_EQ(m.w_dot_cmd_B()[2], 6.0);
  EXPECT_EQ(m.thrust_m_s2(), 8.0);
  EXPECT_EQ(m.status_flags(), msg::CONTROL_FALLBACK);
  EXPECT_EQ(to_msg(out, h, false).status_flags(), 0u);
}
}  // namespace
}  // namespace mavstack::rate_control
