#include "mavstack/replay/replay_schedule.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace mavstack::replay {
namespace {
constexpr std::uint64_t kT0 = 1'700'000'000'000'000'000ull;  // an epoch-like base, as Fast DDS stamps are
constexpr std::uint64_t kMs = 1'000'000;                      // ns
constexpr std::uint64_t kLag = 300'000;                       // recorder receive delay (ns)

RecordedMessage msg(const std::string& topic, std::uint64_t publish_ns, std::uint64_t log_ns) {
  return RecordedMessage{topic, log_ns, publish_ns};
}

// imu every 1 ms, pose at 0 and 2 ms; each received kLag after it was sent.
std::vector<RecordedMessage> imu_pose() {
  return {msg("imu", kT0, kT0 + kLag),          msg("pose", kT0 + 10, kT0 + kLag + 10),
          msg("imu", kT0 + kMs, kT0 + kMs + kLag), msg("imu", kT0 + 2 * kMs, kT0 + 2 * kMs + kLag),
          msg("pose", kT0 + 2 * kMs + 10, kT0 + 2 * kMs + kLag + 10)};
}

std::vector<std::size_t> indices(const std::vector<ScheduledMessage>& s) {
  std::vector<std::size_t> out;
  for (const ScheduledMessage& m : s) out.push_back(m.index);
  return out;
}

std::vector<std::int64_t> offsets(const std::vector<ScheduledMessage>& s) {
  std::vector<std::int64_t> out;
  for (const ScheduledMessage& m : s) out.push_back(m.due_offset_ns);
  return out;
}

// At rate 1 the offsets are the publish times less the first one: the writers' timing, not the recorder's.
TEST(ReplaySchedule, RealTimeOffsetsArePublishTimesFromTheFirst) {
  const auto s = make_schedule(imu_pose(), {}, 1.0);
  EXPECT_EQ(indices(s), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(offsets(s), (std::vector<std::int64_t>{0, 10, kMs, 2 * kMs, 2 * kMs + 10}));
}

// Rate X divides every offset by X.
TEST(ReplaySchedule, RateScalesOffsets) {
  const auto s = make_schedule(imu_pose(), {}, 2.0);
  EXPECT_EQ(offsets(s), (std::vector<std::int64_t>{0, 5, kMs / 2, kMs, kMs + 5}));
  const auto slow = make_schedule(imu_pose(), {}, 0.5);
  EXPECT_EQ(offsets(slow), (std::vector<std::int64_t>{0, 20, 2 * kMs, 4 * kMs, 4 * kMs + 20}));
}

// Offsets are rounded to the nearest ns, not truncated.
TEST(ReplaySchedule, OffsetsRoundToNearestNanosecond) {
  const auto s = make_schedule({msg("imu", kT0, kT0), msg("imu", kT0 + 2, kT0 + 2)}, {}, 3.0);  // 2/3 ns
  EXPECT_EQ(offsets(s), (std::vector<std::int64_t>{0, 1}));
}

// Rate 0 sends everything at once, in order.
TEST(ReplaySchedule, RateZeroMakesEveryOffsetZero) {
  const auto s = make_schedule(imu_pose(), {}, 0.0);
  EXPECT_EQ(indices(s), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(offsets(s), (std::vector<std::int64_t>(5, 0)));
}

// The filter keeps only the named topics; t0 is the earliest selected message, not the file's.
TEST(ReplaySchedule, FilterSelectsTopicsAndRebasesTime) {
  const auto s = make_schedule(imu_pose(), {"pose"}, 1.0);
  EXPECT_EQ(indices(s), (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(offsets(s), (std::vector<std::int64_t>{0, 2 * kMs}));
  EXPECT_EQ(indices(make_schedule(imu_pose(), {"imu", "pose"}, 1.0)), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

// Order is by publish time, not by the recorder's log time, and t0 is the earliest publish time; equal
// times keep file order.
TEST(ReplaySchedule, OrderIsPublishTimeWithTiesInFileOrder) {
  const std::vector<RecordedMessage> m = {msg("imu", kT0 + kMs, kT0 + 3 * kMs),   // logged before the pose
                                          msg("imu", kT0 + 2 * kMs, kT0 + 3 * kMs),
                                          msg("pose", kT0, kT0 + 4 * kMs),       // sent first, logged last
                                          msg("imu", kT0 + 2 * kMs, kT0 + 5 * kMs)};  // tie with index 1
  const auto s = make_schedule(m, {}, 1.0);
  EXPECT_EQ(indices(s), (std::vector<std::size_t>{2, 0, 1, 3}));
  EXPECT_EQ(offsets(s), (std::vector<std::int64_t>{0, kMs, 2 * kMs, 2 * kMs}));
  EXPECT_EQ(indices(make_schedule(m, {}, 0.0)), (std::vector<std::size_t>{2, 0, 1, 3}));
}

// Without a publish time the log time is the message's time, for the order as for t0.
TEST(ReplaySchedule, LogTimeStandsInForMissingPublishTime) {
  const std::vector<RecordedMessage> m = {msg("imu", 0, kT0 + kMs), msg("imu", kT0 + 3 * kMs, kT0 + 4 * kMs),
                                          msg("imu", 0, kT0 + 6 * kMs), msg("imu", 0, kT0)};
  const auto s = make_schedule(m, {}, 1.0);
  EXPECT_EQ(indices(s), (std::vector<std::size_t>{3, 0, 1, 2}));
  EXPECT_EQ(offsets(s), (std::vector<std::int64_t>{0, kMs, 3 * kMs, 6 * kMs}));
}

// Nothing recorded or nothing selected is an empty schedule, not an error.
TEST(ReplaySchedule, EmptyRecordingGivesEmptySchedule) {
  EXPECT_TRUE(make_schedule({}, {}, 1.0).empty());
}

// A topic the recording lacks is an error that lists the recorded ones.
TEST(ReplaySchedule, UnknownTopicListsRecordedTopics) {
  try {
    make_schedule(imu_pose(), {"imu", "vehicle_state"}, 1.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "topic 'vehicle_state' is not in the recording (recorded: imu, pose)");
  }
}

// A negative or non-finite rate is rejected.
TEST(ReplaySchedule, RejectsNegativeOrNonFiniteRate) {
  EXPECT_THROW(make_schedule(imu_pose(), {}, -1.0), std::invalid_argument);
  EXPECT_THROW(make_schedule(imu_pose(), {}, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(make_schedule(imu_pose(), {}, std::numeric_limits<double>::infinity()), std::invalid_argument);
}
}  // namespace
}  // namespace mavstack::replay
