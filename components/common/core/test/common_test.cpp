#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mavstack/common/latency_stats.hpp"
#include "mavstack/common/latest_sample.hpp"
#include "mavstack/common/log.hpp"

namespace mavstack {
namespace {
// Nearest-rank percentiles of 1..100 are the values themselves: p50 = 50, p99 = 99.
TEST(LatencyStats, NearestRankPercentilesOfOneToHundred) {
  LatencyStats stats;
  for (int i = 100; i >= 1; --i) stats.add(i);
  const LatencySummary s = stats.summary();
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.p50, 50.0);
  EXPECT_DOUBLE_EQ(s.p90, 90.0);
  EXPECT_DOUBLE_EQ(s.p99, 99.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
}

// A value older than the allowed age at the caller's stamp time is not handed out.
TEST(LatestSample, StaleValueIsNotFresh) {
  LatestSample<int> slot;
  EXPECT_FALSE(slot.fresh(0, 10).has_value());
  slot.store(7, 1000);
  ASSERT_TRUE(slot.fresh(1010, 10).has_value());
  EXPECT_EQ(*slot.fresh(1010, 10), 7);
  EXPECT_FALSE(slot.fresh(1011, 10).has_value());
  EXPECT_EQ(slot.count(), 1u);
}

// The limiter passes one message per period of stamp time and counts what it dropped.
TEST(RateLimiter, OnePerPeriodAndCountsSuppressed) {
  log::RateLimiter limiter(1.0);
  unsigned long long dropped = 99;
  EXPECT_TRUE(limiter.allow(0, &dropped));
  EXPECT_EQ(dropped, 0u);
  EXPECT_FALSE(limiter.allow(500000000ull, &dropped));
  EXPECT_FALSE(limiter.allow(900000000ull, &dropped));
  EXPECT_TRUE(limiter.allow(1000000000ull, &dropped));
  EXPECT_EQ(dropped, 2u);
}

// A replaced sink receives the level, origin and text; restoring it stops the capture.
TEST(Log, SinkCapturesMessages) {
  std::vector<std::string> lines;
  log::set_sink([&](log::Level level, std::string_view origin, std::string_view text) {
    lines.push_back(std::string(log::level_name(level)) + "|" + std::string(origin) + "|" + std::string(text));
  });
  log::error("dds", "boom");
  log::debug("dds", "hidden at the default level");
  log::set_sink(nullptr);
  log::error("dds", "not captured");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "error|dds|boom");
}
}  // namespace
}  // namespace mavstack

#include "mavstack/common/eigen_arrays.hpp"

namespace mavstack {
namespace {
// Message quaternions are [w, x, y, z]; the conversion must not mix Eigen's storage order in.
TEST(EigenArrays, QuaternionOrderAndVectorRoundTrip) {
  const std::array<double, 4> wxyz{0.5, -0.5, 0.5, 0.5};
  const Eigen::Quaterniond q = to_quaternion(wxyz);
  EXPECT_EQ(q.w(), 0.5);
  EXPECT_EQ(q.x(), -0.5);
  EXPECT_EQ(to_array(q), wxyz);
  const std::array<double, 3> a{1.0, -2.0, 3.5};
  EXPECT_EQ(to_array<3>(to_eigen(a)), a);
  EXPECT_EQ(to_eigen(a).y(), -2.0);
}
}  // namespace
}  // namespace mavstack
