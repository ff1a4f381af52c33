#include <gtest/gtest.h>

#include "mavstack/demo/imu_signal.hpp"
#include "mavstack/demo/stream_monitor.hpp"

namespace mavstack::demo {
namespace {
constexpr std::uint64_t kMs = 1000000;

// Gaps in the sequence count as lost, a repeat as reordered; latency is arrival - stamp.
TEST(StreamMonitor, CountsGapsReorderingAndLatency) {
  StreamMonitor m;
  m.on_sample(1, 0 * kMs, 0 * kMs + 50000);  // 50 us
  m.on_sample(2, 1 * kMs, 1 * kMs + 70000);  // 70 us
  m.on_sample(5, 4 * kMs, 4 * kMs + 30000);  // 3 and 4 lost
  m.on_sample(4, 3 * kMs, 4 * kMs + 40000);  // late: reordered, not lost again
  const StreamSummary s = m.summary();
  EXPECT_EQ(s.received, 4u);
  EXPECT_EQ(s.lost, 2u);
  EXPECT_EQ(s.reordered, 1u);
  EXPECT_DOUBLE_EQ(s.latency_us.max, 1040.0);
  EXPECT_DOUBLE_EQ(s.latency_us.min, 30.0);
}

// 1001 samples 1 ms apart span one second: 1000 Hz.
TEST(StreamMonitor, RateFromArrivalSpan) {
  StreamMonitor m;
  for (std::uint64_t i = 0; i <= 1000; ++i) m.on_sample(i + 1, i * kMs, i * kMs);
  EXPECT_NEAR(m.summary().rate_hz, 1000.0, 1e-9);
  EXPECT_EQ(m.summary().lost, 0u);
}

// The demo signal is gravity on z_B at rest and bounded rates.
TEST(ImuSignal, GravityOnBodyZAndBoundedRates) {
  for (double t = 0.0; t < 5.0; t += 0.01) {
    const ImuValue v = imu_signal(t);
    EXPECT_DOUBLE_EQ(v.accel_B.z(), 9.81);
    EXPECT_LE(v.gyro_B.cwiseAbs().maxCoeff(), 0.5);
  }
}
}  // namespace
}  // namespace mavstack::demo
