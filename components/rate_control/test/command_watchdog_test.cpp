#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "mavstack/rate_control/command_watchdog.hpp"

namespace mavstack::rate_control {
namespace {
constexpr std::uint64_t kImuNs = 10'000'000'000;
constexpr std::uint64_t kTimeoutNs = 50'000'000;  // RateControllerConfig default, 0.05 s

StampedRateCommand command_at(std::uint64_t stamp_ns) {
  StampedRateCommand s;
  s.present = true;
  s.stamp_ns = stamp_ns;
  s.command.w_cmd_B = {0.1, 0.2, 0.3};
  s.command.thrust = 12.0;
  return s;
}

// A command exactly command_timeout_s old is still flown, unchanged.
TEST(CommandWatchdog, FreshUpToTimeout) {
  const CommandWatchdog w{RateControllerConfig{}};
  const CommandSelection s = w.select(command_at(kImuNs - kTimeoutNs), kImuNs);
  EXPECT_EQ(s.status, CommandStatus::kFresh);
  EXPECT_FALSE(s.fallback());
  EXPECT_EQ(s.command.w_cmd_B, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(s.command.thrust, 12.0);
}

// One nanosecond older: stale fallback, hover thrust, zero rates without an attitude.
TEST(CommandWatchdog, StaleAfterTimeout) {
  RateControllerConfig c;
  c.fallback_thrust = 9.7;
  const CommandWatchdog w(c);
  const CommandSelection s = w.select(command_at(kImuNs - kTimeoutNs - 1), kImuNs);
  EXPECT_EQ(s.status, CommandStatus::kStale);
  EXPECT_TRUE(s.fallback());
  EXPECT_EQ(s.command.thrust, 9.7);
  EXPECT_EQ(s.command.w_cmd_B, Eigen::Vector3d::Zero());
}

// No command yet, a NaN command, or one from more than the timeout in the future: fallback.
TEST(CommandWatchdog, MissingNonFiniteOrFutureFallBack) {
  const CommandWatchdog w{RateControllerConfig{}};
  EXPECT_EQ(w.select(StampedRateCommand{}, kImuNs).status, CommandStatus::kNone);
  StampedRateCommand nan = command_at(kImuNs);
  nan.command.w_cmd_B.z() = std::nan("");
  EXPECT_EQ(w.select(nan, kImuNs).status, CommandStatus::kNotFinite);
  EXPECT_EQ(w.select(command_at(kImuNs + kTimeoutNs), kImuNs).status, CommandStatus::kFresh);
  EXPECT_EQ(w.select(command_at(kImuNs + kTimeoutNs + 1), kImuNs).status, CommandStatus::kFromFuture);
}

// With the attitude, the fallback turns z_B toward z_W: pitched by +0.2 rad (nose down about y_B)
// -> w_y = -gain sin 0.2; the magnitude is capped at fallback_max_rate.
TEST(CommandWatchdog, FallbackLevelsWithAttitude) {
  RateControllerConfig c;
  c.fallback_level_gain = 2.0;
  c.fallback_max_rate = 1.0;
  const CommandWatchdog w(c);
  const Eigen::Quaterniond pitched(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  CommandSelection s = w.select(StampedRateCommand{}, kImuNs, pitched);
  EXPECT_NEAR(s.command.w_cmd_B.y(), -2.0 * std::sin(0.2), 1e-12);
  EXPECT_NEAR(s.command.w_cmd_B.x(), 0.0, 1e-12);
  EXPECT_EQ(s.command.w_cmd_B.z(), 0.0);
  EXPECT_EQ(s.command.thrust, c.fallback_thrust);

  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));
  s = w.select(StampedRateCommand{}, kImuNs, rolled);
  EXPECT_NEAR(s.command.w_cmd_B.norm(), 1.0, 1e-12);  // 2 sin 1 = 1.68 capped
  EXPECT_LT(s.command.w_cmd_B.x(), 0.0);

  // A fresh command is not touched by the attitude.
  s = w.select(command_at(kImuNs), kImuNs, rolled);
  EXPECT_EQ(s.command.w_cmd_B, Eigen::Vector3d(0.1, 0.2, 0.3));

  // A NaN attitude gives zero rates rather than NaN.
  Eigen::Quaterniond bad = rolled;
  bad.coeffs().setConstant(std::nan(""));
  s = w.select(StampedRateCommand{}, kImuNs, bad);
  EXPECT_EQ(s.command.w_cmd_B, Eigen::Vector3d::Zero());
}
}  // namespace
}  // namespace mavstack::rate_control
