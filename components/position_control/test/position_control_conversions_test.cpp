#include <gtest/gtest.h>

#include "position_control_conversions.hpp"

namespace mavstack::position_control {
namespace {
// VehicleState fields land in the right core fields; [w, x, y, z] order kept; initializing = invalid.
TEST(PositionControlConversions, StateFieldsAndValidity) {
  msg::VehicleState m;
  m.header().stamp_ns(5000);
  m.p_W({1, 2, 3});
  m.v_W({4, 5, 6});
  m.a_W({7, 8, 9});
  m.q_WB({0.0, 1.0, 0.0, 0.0});
  m.status_flags(msg::STATE_OK);
  ControllerState s = to_core(m);
  EXPECT_EQ(s.stamp_ns, 5000u);
  EXPECT_EQ(s.p_W, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.v_W, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(s.a_W, Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(s.q_WB.x(), 1.0);
  EXPECT_EQ(s.q_WB.w(), 0.0);
  EXPECT_TRUE(s.valid);
  m.status_flags(msg::STATE_INITIALIZING);
  EXPECT_FALSE(to_core(m).valid);
}

// The command keeps the input's stamps (latency is measured on them) and maps every flag.
TEST(PositionControlConversions, CommandStampsAndFlags) {
  PositionCommand c;
  c.w_cmd_B = Eigen::Vector3d(0.1, -0.2, 0.3);
  c.thrust = 9.5;
  c.flags = kFallback | kNoTrajectory | kThrustLimited;
  msg::StampHeader in;
  in.stamp_ns(2000);
  in.sample_stamp_ns(1500);
  const msg::RateThrustCommand m = to_msg(c, in);
  EXPECT_EQ(m.header().stamp_ns(), 2000u);
  EXPECT_EQ(m.header().sample_stamp_ns(), 1500u);
  EXPECT_EQ(m.w_cmd_B()[1], -0.2);
  EXPECT_EQ(m.thrust_m_s2(), 9.5);
  EXPECT_EQ(m.status_flags(), msg::CONTROL_FALLBACK | msg::CONTROL_NO_TRAJECTORY | msg::CONTROL_THRUST_LIMITED);
  EXPECT_EQ(to_msg_flags(0), 0u);
}
}  // namespace
}  // namespace mavstack::position_control
