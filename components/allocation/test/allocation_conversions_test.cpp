#include <gtest/gtest.h>

#include "allocation_conversions.hpp"

namespace mavstack::allocation {
namespace {
// u_i keeps its order [dw/dt, T]; a failure set must match the vehicle's rotor count.
TEST(AllocationConversions, RequestOrderAndFailureSetSize) {
  msg::AngularAccelThrust u;
  u.w_dot_cmd_B({1.0, -2.0, 3.0});
  u.thrust_m_s2(9.5);
  EXPECT_EQ(to_core(u), Eigen::Vector4d(1.0, -2.0, 3.0, 9.5));
  msg::RotorFailureSet f;
  f.rotor_count(6);
  f.failed()[1] = true;
  std::string why;
  const auto set = failed_set(f, 6, &why);
  ASSERT_TRUE(set.has_value());
  EXPECT_EQ(*set, std::vector<bool>({false, true, false, false, false, false}));
  EXPECT_FALSE(failed_set(f, 4, &why).has_value());
  EXPECT_NE(why.find("does not match"), std::string::npos);
}

// Speeds, stamps, saturation and the passed-on fallback flag reach the RotorCommand.
TEST(AllocationConversions, CommandFieldsAndFlags) {
  AllocationResult r;
  r.rotor_speeds_rad_s = RotorVector::Constant(4, 500.0);
  r.rotor_speeds_rad_s[2] = 100.0;
  r.saturated = true;
  r.attainable_axes = 11;
  msg::AngularAccelThrust u;
  u.header().stamp_ns(42);
  u.header().sample_stamp_ns(40);
  u.status_flags(msg::CONTROL_FALLBACK);
  const msg::RotorCommand m = to_msg(r, 4, u);
  EXPECT_EQ(m.header().stamp_ns(), 42u);
  EXPECT_EQ(m.header().sample_stamp_ns(), 40u);
  EXPECT_EQ(m.rotor_count(), 4);
  EXPECT_EQ(m.speed_rad_s()[2], 100.0);
  EXPECT_EQ(m.speed_rad_s()[4], 0.0);
  EXPECT_EQ(m.status_flags(), msg::CONTROL_SATURATED | msg::CONTROL_FALLBACK);
  EXPECT_EQ(m.attainable_axes(), 11u);
}
}  // namespace
}  // namespace mavstack::allocation
