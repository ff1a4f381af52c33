#pragma once
// When to send each recorded message again (`mav replay`). Pure core: std only, no DDS, no clock; the
// caller reads the recording, owns the payloads and sleeps until the due times.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mavstack::replay {
/// What the scheduler needs of one recorded message (its payload stays with the caller).
struct RecordedMessage {
  std::string topic;                 // topic name as the caller filters by (mav replay: catalog key, "imu")
  std::uint64_t log_time_ns{0};      // recorder receive time (MCAP log time)
  std::uint64_t publish_time_ns{0};  // DDS source timestamp (MCAP publish time); 0: unknown
};

/// One message to send: `index` into the recorded messages, due `due_offset_ns` after the replay start
/// (wall time, may be negative for a message whose publish time precedes the first one's).
struct ScheduledMessage {
  std::int64_t due_offset_ns{0};
  std::size_t index{0};
};

/// The messages of `topics` (empty: all) in file order by log time, ties in file order. Each message's time
/// t is its publish time, or its log time when the publish time is 0; with t0 the time of the first
/// selected message, the due offset is (t - t0) / rate, rounded to the nearest ns. `rate` 1 is real time,
/// 2 twice as fast; 0 sends everything at once (every offset 0).
/// @throws std::invalid_argument if rate is negative or not finite, or if a name in `topics` is in no
/// message (the message lists the recorded topics).
std::vector<ScheduledMessage> make_schedule(const std::vector<RecordedMessage>& messages,
                                            const std::vector<std::string>& topics, double rate);
}  // namespace mavstack::replay
