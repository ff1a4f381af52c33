// RotorSpeeds -> rad/s (Eq. 19), DDS-free.
#include <gtest/gtest.h>

#include "sysid_conversions.hpp"

namespace mavstack::sysid {
namespace {

// The raw units times c_m are the speeds; an invalid count or unit is refused.
TEST(SysidConversions, RawUnitsTimesUnitAreTheSpeeds) {
  msg::RotorSpeeds m;
  m.rotor_count(6);
  m.speed_unit_rad_s(5.3145);
  for (int i = 0; i < 6; ++i) m.speed_raw()[static_cast<std::size_t>(i)] = static_cast<unsigned short>(100 + i);
  const auto n = to_core(m);
  ASSERT_TRUE(n.has_value());
  ASSERT_EQ(n->size(), 6);
  EXPECT_DOUBLE_EQ((*n)[5], 105 * 5.3145);
  m.rotor_count(9);
  EXPECT_FALSE(to_core(m).has_value());
  m.rotor_count(6);
  m.speed_unit_rad_s(0.0);
  EXPECT_FALSE(to_core(m).has_value());
}

}  // namespace
}  // namespace mavstack::sysid
