#include <gtest/gtest.h>

#include <cmath>

#include "mavstack/common/error_stats.hpp"

namespace mavstack {
namespace {
constexpr std::uint64_t kFirstNs = 1'000'000'000;
constexpr std::uint64_t kLastNs = 3'500'000'000;

// Two errors (3, 4, 0) and (0, 0, 1) m: |e| = 5 and 1, so rms = sqrt((25 + 1) / 2), per axis sqrt(e_i^2 / 2).
TEST(ErrorStats, RmsAndMaximumOfTwoSamples) {
  ErrorStats s;
  s.add(kFirstNs, Eigen::Vector3d(3.0, 4.0, 0.0));
  s.add(kLastNs, Eigen::Vector3d(0.0, 0.0, -1.0));
  EXPECT_EQ(s.samples, 2u);
  EXPECT_DOUBLE_EQ(s.rms_m(), std::sqrt(13.0));
  EXPECT_DOUBLE_EQ(s.max_m, 5.0);
  EXPECT_DOUBLE_EQ(s.rms_axis_m().x(), std::sqrt(4.5));
  EXPECT_DOUBLE_EQ(s.rms_axis_m().y(), std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(s.rms_axis_m().z(), std::sqrt(0.5));
  EXPECT_EQ(s.max_axis_m, Eigen::Vector3d(3.0, 4.0, 1.0));
  EXPECT_DOUBLE_EQ(s.duration_s(), 2.5);
}

// No samples: every statistic is 0 (not NaN), so that an empty phase prints as zeros.
TEST(ErrorStats, EmptyIsZero) {
  const ErrorStats s;
  EXPECT_EQ(s.rms_m(), 0.0);
  EXPECT_EQ(s.rms_axis_m(), Eigen::Vector3d::Zero());
  EXPECT_EQ(s.max_m, 0.0);
  EXPECT_EQ(s.duration_s(), 0.0);
}
}  // namespace
}  // namespace mavstack
