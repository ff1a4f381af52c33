#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mavstack/rate_control/rate_controller.hpp"

namespace mavstack::rate_control {
namespace {

// dw/dt_cmd = K_w (w_cmd - w_meas) with a different gain on each axis (Sec. III-C).
TEST(RateController, AppliesPerAxisGains) {
  RateControllerConfig c;
  c.k_w = {20.0, 15.0, 8.0};
  const RateController ctrl(c);
  RateCommand cmd;
  cmd.w_cmd_B = {1.0, -0.5, 0.25};
  cmd.thrust = 11.0;
  const RateOutput out = ctrl.update(cmd, Eigen::Vector3d(0.5, 0.5, -0.25));
  EXPECT_DOUBLE_EQ(out.w_dot_cmd_B.x(), 20.0 * 0.5);
  EXPECT_DOUBLE_EQ(out.w_dot_cmd_B.y(), 15.0 * -1.0);
  EXPECT_DOUBLE_EQ(out.w_dot_cmd_B.z(), 8.0 * 0.5);
  EXPECT_EQ(out.thrust, 11.0);  // passed through
  EXPECT_FALSE(out.fallback);
}

// Matching rates need no angular acceleration.
TEST(RateController, ZeroErrorZeroOutput) {
  const RateController ctrl{RateControllerConfig{}};
  RateCommand cmd;
  cmd.w_cmd_B = {0.3, -0.2, 0.1};
  cmd.thrust = 9.81;
  EXPECT_EQ(ctrl.update(cmd, cmd.w_cmd_B).w_dot_cmd_B, Eigen::Vector3d::Zero());
}

// NaN in the measurement or the command: hold the rates (w_dot = 0), flagged; NaN thrust -> hover.
TEST(RateController, NonFiniteInputsFallBack) {
  RateControllerConfig c;
  c.fallback_thrust = 9.5;
  const RateController ctrl(c);
  RateCommand cmd;
  cmd.w_cmd_B = {1.0, 0.0, 0.0};
  cmd.thrust = 10.0;
  RateOutput out = ctrl.update(cmd, Eigen::Vector3d(std::nan(""), 0.0, 0.0));
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(out.w_dot_cmd_B, Eigen::Vector3d::Zero());
  EXPECT_EQ(out.thrust, 10.0);
  cmd.thrust = std::nan("");
  out = ctrl.update(cmd, Eigen::Vector3d::Zero());
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(out.thrust, 9.5);
  EXPECT_DOUBLE_EQ(out.w_dot_cmd_B.x(), 20.0);
}

// The constructor validates a struct filled in code.
TEST(RateController, RejectsNonPositiveGain) {
  RateControllerConfig c;
  c.k_w.y() = 0.0;
  EXPECT_THROW(RateController{c}, std::invalid_argument);
  c.k_w.y() = std::nan("");
  EXPECT_THROW(RateController{c}, std::invalid_argument);
}
}  // namespace
}  // namespace mavstack::rate_control
