#include "mavstack/replay/replay_pacer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mavstack::replay {
namespace {
constexpr std::int64_t kStart = 5'000'000'000;  // ns on the caller's clock
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kCatchUp = 10 * kMs;

// On time, every deadline is start + offset: one absolute time line, no accumulated sleep error.
TEST(ReplayPacer, DeadlinesAreStartPlusOffsetWhenOnTime) {
  ReplayPacer p(kStart, kCatchUp);
  for (std::int64_t i = 0; i < 5; ++i) {
    const std::int64_t d = p.deadline(i * kMs);
    EXPECT_EQ(d, kStart + i * kMs);
    p.sent(d, d + kMs / 2);  // always half a millisecond late: not carried over
  }
  EXPECT_EQ(p.shift_ns(), 0);
  EXPECT_EQ(p.stalls(), 0u);
  EXPECT_EQ(p.max_late_ns(), kMs / 2);
}

// Lateness up to max_catch_up is caught up: the next deadlines stay where they were (a short burst).
TEST(ReplayPacer, ShortDelayIsCaughtUp) {
  ReplayPacer p(kStart, kCatchUp);
  p.sent(p.deadline(0), kStart + kCatchUp);
  EXPECT_EQ(p.deadline(kMs), kStart + kMs);
  EXPECT_EQ(p.stalls(), 0u);
}

// After a stall the later messages keep their spacing from the stalled one rather than leaving at once.
TEST(ReplayPacer, StallShiftsLaterDeadlines) {
  ReplayPacer p(kStart, kCatchUp);
  const std::int64_t stall = 250 * kMs;
  p.sent(p.deadline(0), kStart + stall);
  EXPECT_EQ(p.deadline(kMs), kStart + stall + kMs);
  EXPECT_EQ(p.shift_ns(), stall);
  EXPECT_EQ(p.stalls(), 1u);
  EXPECT_EQ(p.max_late_ns(), stall);
}

// A message whose offset precedes its predecessor's is due with it, and is not counted late for that.
TEST(ReplayPacer, EarlierOffsetIsDueWithThePreviousMessage) {
  ReplayPacer p(kStart, kCatchUp);
  const std::int64_t d0 = p.deadline(40 * kMs);
  p.sent(d0, d0);
  const std::int64_t d1 = p.deadline(0);  // publish time 40 ms before the previous message's
  EXPECT_EQ(d1, d0);
  p.sent(d1, d1);
  EXPECT_EQ(p.stalls(), 0u);
  EXPECT_EQ(p.deadline(41 * kMs), kStart + 41 * kMs);
}

// A negative catch-up bound is a programming error.
TEST(ReplayPacer, RejectsNegativeCatchUp) {
  EXPECT_THROW(ReplayPacer(kStart, -1), std::invalid_argument);
}
}  // namespace
}  // namespace mavstack::replay
