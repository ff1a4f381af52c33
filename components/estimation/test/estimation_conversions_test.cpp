#include <gtest/gtest.h>

#include <cmath>

#include "estimation_conversions.hpp"

namespace mavstack::estimation {
namespace {
// The pose's own covariance is used only when it is a usable one (finite, positive diagonal).
TEST(EstimationConversions, PoseCovarianceUsedOnlyWhenUsable) {
  msg::PoseMeasurement p;
  p.header().stamp_ns(50);
  p.p_W({1, 2, 3});
  p.q_WB({1, 0, 0, 0});
  EXPECT_FALSE(to_core(p).has_covariance);  // all zero: the configured noise
  for (int i = 0; i < 6; ++i) p.covariance()[static_cast<std::size_t>(i * 7)] = 1e-4;
  PoseInput in = to_core(p);
  EXPECT_TRUE(in.has_covariance);
  EXPECT_EQ(in.covariance(2, 2), 1e-4);
  EXPECT_EQ(in.stamp_ns, 50u);
  EXPECT_EQ(in.p_W, Eigen::Vector3d(1, 2, 3));
  p.covariance()[7] = std::nan("");
  EXPECT_FALSE(to_core(p).has_covariance);
}

// The estimate lands in VehicleState with its stamps, biases, variances and mode flags.
TEST(EstimationConversions, StateFieldsAndFlags) {
  StateEstimate e;
  e.stamp_ns = 1000;
  e.mode = EstimatorMode::kDegraded;
  e.outlier_rejected = true;
  e.p_W = Eigen::Vector3d(1, 2, 3);
  e.a_W = Eigen::Vector3d(0.1, 0.2, 0.3);
  e.b_w_B = Eigen::Vector3d(0.01, 0.02, 0.03);
  e.variance[14] = 0.5;
  msg::StampHeader imu;
  imu.stamp_ns(1000);
  const msg::VehicleState m = to_msg(e, imu);
  EXPECT_EQ(m.header().stamp_ns(), 1000u);
  EXPECT_EQ(m.p_W()[2], 3.0);
  EXPECT_EQ(m.a_W()[1], 0.2);
  EXPECT_EQ(m.gyro_bias_B()[2], 0.03);
  EXPECT_EQ(m.covariance_diag()[14], 0.5);
  EXPECT_EQ(m.status_flags(), msg::STATE_DEGRADED | msg::STATE_OUTLIER_REJECTED);
  e.mode = EstimatorMode::kInitializing;
  e.outlier_rejected = false;
  EXPECT_EQ(to_msg(e, imu).status_flags(), msg::STATE_INITIALIZING);
}
}  // namespace
}  // namespace mavstack::estimation
