// LatencyHistogram: nearest-rank percentiles at 1-us resolution, the exact maximum, overflow.
#include <gtest/gtest.h>

#include "mavstack/common/latency_stats.hpp"

namespace mavstack {
namespace {
TEST(LatencyHistogram, NearestRankPercentilesAtMicrosecondResolution) {
  LatencyHistogram h(1'000'000);
  EXPECT_EQ(h.percentile_ns(0.5), 0u);
  for (std::uint64_t us = 1; us <= 100; ++us) h.add(us * 1000 - 500);  // 0.5, 1.5, ..., 99.5 us
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.max_ns(), 99'500u);
  EXPECT_EQ(h.percentile_ns(0.50), 50'000u);  // the 50th value, 49.5 us, in the bin [49, 50) us
  EXPECT_EQ(h.percentile_ns(0.99), 99'000u);
  EXPECT_EQ(h.percentile_ns(1.00), 99'500u);  // the upper edge is capped at the maximum
  EXPECT_EQ(h.percentile_ns(0.001), 1'000u);
}

TEST(LatencyHistogram, ValuesBeyondTheRangeCountInTheLastBinWithTheirMaximum) {
  LatencyHistogram h(10'000);  // bins up to 10 us
  for (int i = 0; i < 98; ++i) h.add(2'000);
  h.add(50'000);
  h.add(3'000'000);
  EXPECT_EQ(h.percentile_ns(0.98), 3'000u);
  EXPECT_EQ(h.percentile_ns(0.99), 3'000'000u);  // in the overflow bin: its maximum, an upper bound
  EXPECT_EQ(h.max_ns(), 3'000'000u);
  EXPECT_EQ(h.percentile_ns(1.0), 3'000'000u);
}
}  // namespace
}  // namespace mavstack
