#include "mavstack/common/sample_gate.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace mavstack {
namespace {
constexpr std::uint64_t kMs = 1'000'000;
constexpr std::uint64_t kFarFuture = 3'600'000 * kMs;  // an hour ahead: a clock that is simply wrong

// A stream of 1 kHz samples numbered from `seq`, stamped from `t0`.
struct Stream {
  SampleGate& gate;
  std::uint64_t t;
  std::uint64_t seq;
  SampleVerdict next() {
    const SampleVerdict v = gate.check(t, seq, true);
    t += kMs;
    ++seq;
    return v;
  }
};

// A nominal stream is accepted sample by sample and nothing is counted but acceptances.
TEST(SampleGate, NominalStreamIsAcceptedWithoutRejections) {
  SampleGate gate;
  Stream s{gate, 0, 1};
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(s.next(), SampleVerdict::kAccepted) << "sample " << i;
  EXPECT_EQ(gate.counters().accepted, 1000u);
  EXPECT_EQ(gate.counters().rejected(), 0u);
  EXPECT_EQ(gate.counters().timeline_changes, 0u);
}

// One far-future sample in the middle of a stream is rejected and counted; the stream goes on.
TEST(SampleGate, FarFutureSampleMidStreamIsRejectedAndTheStreamRecovers) {
  SampleGate gate;
  Stream s{gate, 5 * kMs, 1};
  for (int i = 0; i < 10; ++i) ASSERT_EQ(s.next(), SampleVerdict::kAccepted);
  EXPECT_EQ(gate.check(s.t + kFarFuture, s.seq, true), SampleVerdict::kFuture);
  for (int i = 0; i < 10; ++i) ASSERT_EQ(s.next(), SampleVerdict::kAccepted) << "sample " << i << " after";
  EXPECT_EQ(gate.counters().future, 1u);
  EXPECT_EQ(gate.counters().rejected(), 1u);
  EXPECT_EQ(gate.last_stamp_ns(), s.t - kMs);
}

// A lone far-future first sample does not win: the sane samples after it take over at once.
TEST(SampleGate, FarFutureFirstSampleIsOutvotedByTheNextSaneOne) {
  SampleGate gate;
  EXPECT_EQ(gate.check(kFarFuture, 1, true), SampleVerdict::kAccepted);  // no expectation yet
  Stream s{gate, 0, 2};
  EXPECT_EQ(s.next(), SampleVerdict::kNewTimeline);
  for (int i = 0; i < 10; ++i) ASSERT_EQ(s.next(), SampleVerdict::kAccepted) << "sample " << i;
  EXPECT_EQ(gate.last_stamp_ns(), s.t - kMs);
  // Now that the timeline is confirmed, a far-future sample no longer takes over.
  EXPECT_EQ(gate.check(s.t + kFarFuture, s.seq, true), SampleVerdict::kFuture);
}

// A far-past first sample is outvoted by timeline_samples agreeing sane samples after it.
TEST(SampleGate, FarPastFirstSampleIsOutvotedAfterTimelineSamples) {
  const SampleGateConfig config;
  SampleGate gate(config);
  EXPECT_EQ(gate.check(0, 1, true), SampleVerdict::kAccepted);
  Stream s{gate, kFarFuture, 2};
  for (int i = 1; i < config.timeline_samples; ++i) ASSERT_EQ(s.next(), SampleVerdict::kFuture) << "vote " << i;
  EXPECT_EQ(s.next(), SampleVerdict::kNewTimeline);
  EXPECT_EQ(s.next(), SampleVerdict::kAccepted);
  EXPECT_EQ(gate.counters().future, static_cast<std::uint64_t>(config.timeline_samples - 1));
}

// The simulator restarted (time back to 0, numbers from 1): adopted on the timeline_samples-th sample.
TEST(SampleGate, TimelineJumpIsAdoptedAfterConsistentSamples) {
  for (const int n : {1, 2, 3, 5}) {
    SampleGateConfig config;
    config.timeline_samples = n;
    SampleGate gate(config);
    Stream before{gate, 0, 1};
    for (int i = 0; i < 20 * n; ++i) ASSERT_EQ(before.next(), SampleVerdict::kAccepted);
    Stream after{gate, 0, 1};
    for (int i = 1; i < n; ++i) ASSERT_EQ(after.next(), SampleVerdict::kReordered) << "n " << n << ", vote " << i;
    EXPECT_EQ(after.next(), SampleVerdict::kNewTimeline) << "n " << n;
    EXPECT_EQ(after.next(), SampleVerdict::kAccepted) << "n " << n;
    EXPECT_EQ(gate.counters().timeline_changes, 1u);
    EXPECT_EQ(gate.counters().reordered, static_cast<std::uint64_t>(n - 1));
  }
}

// A forward jump (a stall longer than max_jump) is adopted the same way; candidates interrupted by an
// accepted sample start again, so interleaved stray samples never take over.
TEST(SampleGate, ForwardJumpNeedsConsecutiveCandidates) {
  SampleGate gate;
  Stream s{gate, 0, 1};
  for (int i = 0; i < 10; ++i) s.next();
  const std::uint64_t jump = s.t + 5'000 * kMs;
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(gate.check(jump + static_cast<std::uint64_t>(i) * kMs, 100 + static_cast<std::uint64_t>(i), true),
              SampleVerdict::kFuture);
    ASSERT_EQ(s.next(), SampleVerdict::kAccepted);
  }
  EXPECT_EQ(gate.counters().timeline_changes, 0u);
  EXPECT_EQ(gate.check(jump, s.seq, true), SampleVerdict::kFuture);
  EXPECT_EQ(gate.check(jump + kMs, s.seq + 1, true), SampleVerdict::kFuture);
  EXPECT_EQ(gate.check(jump + 2 * kMs, s.seq + 2, true), SampleVerdict::kNewTimeline);
  EXPECT_EQ(gate.last_stamp_ns(), jump + 2 * kMs);
}

// A writer that restarts (seq back to 1) on the same clock is a new sequence, accepted and counted.
TEST(SampleGate, WriterRestartOnTheSameClockIsAccepted) {
  SampleGate gate;
  Stream s{gate, 0, 1};
  for (int i = 0; i < 50; ++i) s.next();
  Stream respawned{gate, s.t + 30 * kMs, 1};
  for (int i = 0; i < 10; ++i) ASSERT_EQ(respawned.next(), SampleVerdict::kAccepted) << "sample " << i;
  EXPECT_EQ(gate.counters().writer_restarts, 1u);
  EXPECT_EQ(gate.counters().rejected(), 0u);
}

// Duplicates and reordered samples are counted, never accepted; a protocol re-send is neither.
TEST(SampleGate, DuplicatesAndReorderingAreCounted) {
  SampleGate gate;
  EXPECT_EQ(gate.check(10 * kMs, 10, true), SampleVerdict::kAccepted);
  EXPECT_EQ(gate.check(10 * kMs, 10, true), SampleVerdict::kDuplicate);        // the same sample again
  EXPECT_EQ(gate.check(10 * kMs, 10, true, true), SampleVerdict::kRepeat);     // asked for again (lockstep)
  EXPECT_EQ(gate.check(11 * kMs, 10, true), SampleVerdict::kDuplicate);        // its number, another stamp
  EXPECT_EQ(gate.check(9 * kMs, 9, true), SampleVerdict::kReordered);          // older
  EXPECT_EQ(gate.check(10 * kMs, 11, true), SampleVerdict::kReordered);        // newer number, same stamp
  EXPECT_EQ(gate.check(12 * kMs, 8, true), SampleVerdict::kReordered);         // older number, newer stamp
  EXPECT_EQ(gate.check(11 * kMs, 11, true), SampleVerdict::kAccepted);
  const SampleGateCounters& c = gate.counters();
  EXPECT_EQ(c.duplicate, 2u);
  EXPECT_EQ(c.reordered, 3u);
  EXPECT_EQ(c.repeats, 1u);
  EXPECT_EQ(c.accepted, 2u);
  EXPECT_EQ(gate.last_stamp_ns(), 11 * kMs);
}

// Non-finite samples are rejected whatever their stamp; unnumbered writers (seq 0) are checked on stamps.
TEST(SampleGate, NonFiniteRejectedAndUnnumberedCheckedOnStamps) {
  SampleGate gate;
  EXPECT_EQ(gate.check(0, 0, false), SampleVerdict::kNonFinite);
  EXPECT_FALSE(gate.has_timeline());
  EXPECT_EQ(gate.check(0, 0, true), SampleVerdict::kAccepted);
  EXPECT_EQ(gate.check(kMs, 0, true), SampleVerdict::kAccepted);
  EXPECT_EQ(gate.check(kMs, 0, true), SampleVerdict::kDuplicate);
  EXPECT_EQ(gate.check(kMs / 2, 0, true), SampleVerdict::kReordered);
  EXPECT_EQ(gate.check(2 * kMs, 0, false), SampleVerdict::kNonFinite);
  EXPECT_EQ(gate.counters().non_finite, 2u);
  EXPECT_EQ(gate.reject(SampleVerdict::kBadSize), SampleVerdict::kBadSize);
  EXPECT_EQ(gate.counters().bad_size, 1u);
}

// A reset clears the history: a stream on any timeline is accepted from its first sample after it.
TEST(SampleGate, ResetClearsTheHistory) {
  SampleGate gate;
  Stream s{gate, kFarFuture, 1};
  for (int i = 0; i < 10; ++i) s.next();
  gate.reset();
  Stream fresh{gate, 0, 1};
  for (int i = 0; i < 10; ++i) ASSERT_EQ(fresh.next(), SampleVerdict::kAccepted) << "sample " << i;
  EXPECT_EQ(gate.counters().rejected(), 0u);
}

// The counters reach the status with one naming scheme, and the report knows which ones are rejections.
TEST(SampleGate, CounterNamesFollowOneScheme) {
  SampleGate gate;
  gate.check(0, 1, true);
  gate.check(kFarFuture, 2, true);
  std::vector<std::pair<std::string, std::uint64_t>> counters;
  append_gate_counters("angular_accel_thrust", gate.counters(), &counters, true);
  ASSERT_EQ(counters.size(), 7u);
  for (const auto& [name, value] : counters) {
    EXPECT_LE(name.size(), 32u) << name;
    EXPECT_EQ(name.rfind("angular_accel_thrust_", 0), 0u) << name;
    const bool rejection = name != "angular_accel_thrust_restarts" && name != "angular_accel_thrust_timelines";
    EXPECT_EQ(is_rejection_counter(name), rejection) << name;
    EXPECT_EQ(value, name == "angular_accel_thrust_future" ? 1u : 0u) << name;
  }
  EXPECT_TRUE(is_rejection_counter("poses_dropped"));
  EXPECT_FALSE(is_rejection_counter("updates"));
}
}  // namespace
}  // namespace mavstack
