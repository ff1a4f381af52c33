// The runtime's deadline monitoring: whole periods without a sample, counted once each, from the first
// sample on; the monitor thread counts them without being woken by samples.
#include "mavstack/dds/deadline_monitor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace mavstack::dds {
namespace {
TEST(DeadlineWatch, CountsEachWholePeriodWithoutASampleOnce) {
  DeadlineWatch w(1000);
  EXPECT_EQ(check_deadline(w, 50'000), DeadlineWatch::kNever);  // no sample yet: nothing to miss
  EXPECT_TRUE(w.note_sample(5000));
  EXPECT_FALSE(w.note_sample(5000));
  EXPECT_EQ(check_deadline(w, 5999), 6000);
  EXPECT_EQ(w.misses.load(), 0u);
  EXPECT_EQ(check_deadline(w, 6000), 7000);  // [5000, 6000) had no sample
  EXPECT_EQ(w.misses.load(), 1u);
  EXPECT_EQ(check_deadline(w, 6000), 7000);  // checked again: not counted twice
  EXPECT_EQ(check_deadline(w, 9500), 10'000);  // [6000, 9000): three more
  EXPECT_EQ(w.misses.load(), 4u);
  w.note_sample(9700);  // [9000, 9700) ended with a sample: no miss, the period restarts at it
  EXPECT_EQ(check_deadline(w, 10'500), 10'700);
  EXPECT_EQ(w.misses.load(), 4u);
  EXPECT_EQ(check_deadline(w, 12'699), 12'700);  // [9700, 11700)
  EXPECT_EQ(w.misses.load(), 6u);
}

TEST(DeadlineWatch, SamplesWithinThePeriodNeverMiss) {
  DeadlineWatch w(1000);
  for (std::int64_t t = 0; t <= 100'000; t += 999) {
    w.note_sample(t);
    EXPECT_EQ(check_deadline(w, t + 999), t + 1000);
  }
  EXPECT_EQ(w.misses.load(), 0u);
}

// The thread: a watch fed faster than its period has no miss; once the samples stop it counts the periods
// that pass, never more than have passed. Timing-tolerant: only a gap the test itself saw can excuse a miss.
TEST(DeadlineMonitor, CountsTheStoppedPeriodsAndNoneWhileFed) {
  constexpr std::int64_t kPeriod = 50'000'000;  // 50 ms
  DeadlineMonitor monitor;
  DeadlineWatch w(kPeriod);
  monitor.add(&w);
  std::int64_t last = deadline_clock_ns(), max_gap = 0;
  for (int i = 0; i < 100; ++i) {
    const std::int64_t now = deadline_clock_ns();
    max_gap = std::max(max_gap, now - last);
    monitor.note_sample(w);
    last = now;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (max_gap < kPeriod) {
    EXPECT_EQ(w.misses.load(), 0u) << "fed every " << max_gap << " ns at most";
  }
  const std::uint64_t before = w.misses.load();
  const std::int64_t stopped = last;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (w.misses.load() < before + 5 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const std::int64_t elapsed = deadline_clock_ns() - stopped;
  const std::uint64_t counted = w.misses.load() - before;
  EXPECT_GE(counted, 5u);
  EXPECT_LE(counted, static_cast<std::uint64_t>(elapsed / kPeriod)) << "counted ahead of time";
  monitor.remove(&w);
  const std::uint64_t removed_at = w.misses.load();
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  EXPECT_EQ(w.misses.load(), removed_at);  // a removed watch is no longer touched
}
}  // namespace
}  // namespace mavstack::dds
