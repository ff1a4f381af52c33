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

/// One message to send: `index` into the recorded messages, due `due_offset_ns` (>= 0, non-decreasing
/// along a schedule) after the replay start (wall time).
struct ScheduledMessage {
  std::int64_t due_offset_ns{0};
  std::size_t index{0};
};

/// The messages of `topics` (empty: all) ordered by their time t, ties in file order. t is the publish
/// time, or the log time when the publish time is 0; with t0 the earliest t selected, the due offset is
/// (t - t0) / rate, rounded to the nearest ns. `rate` 1 is real time, 2 twice as fast; 0 sends everything
/// at once (every offset 0, same order).
///
/// Why publish time and not the file's log-time order: log time is when the recorder, another process
/// with one deep reader per topic, took the sample; across topics it can be off by hundreds of ms (in a
/// lockstep flight a pose was logged up to 195 ms before the imu sample of its stamp). The publish time
/// is the writer's own clock at write: for the samples of one process it is their send order exactly, the
/// order in which the flown components received them.
/// @throws std::invalid_argument if rate is negative or not finite, or if a name in `topics` is in no
/// message (the message lists the recorded topics).
std::vector<ScheduledMessage> make_schedule(const std::vector<RecordedMessage>& messages,
                                            const std::vector<std::string>& topics, double rate);
}  // namespace mavstack::replay
