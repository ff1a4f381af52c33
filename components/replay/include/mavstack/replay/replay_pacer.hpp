#pragma once
// Wall-clock deadlines for a replay schedule. Pure: the caller reads the clock and passes the times in.
#include <cstdint>

namespace mavstack::replay {
/// Deadline of each scheduled message: start + due offset on one absolute time line (sleep errors do not
/// accumulate), never before the previous deadline (a message whose offset precedes its predecessor's is
/// due with it). A message sent more than `max_catch_up_ns` after its deadline is a stall: every later
/// deadline moves by that lateness, so the messages after a stall keep their recorded spacing instead of
/// leaving in one burst that a best-effort reader cannot take.
class ReplayPacer {
 public:
  /// @throws std::invalid_argument if max_catch_up_ns < 0.
  ReplayPacer(std::int64_t start_ns, std::int64_t max_catch_up_ns);

  /// The deadline (ns, caller's clock) of the next message, due `due_offset_ns` after the start.
  std::int64_t deadline(std::int64_t due_offset_ns) const;
  /// The next message, due at `deadline_ns`, left at `now_ns`.
  void sent(std::int64_t deadline_ns, std::int64_t now_ns);

  std::int64_t shift_ns() const { return shift_ns_; }  // sum of the stalls so far
  std::uint64_t stalls() const { return stalls_; }
  std::int64_t max_late_ns() const { return max_late_ns_; }  // latest send after its deadline

 private:
  std::int64_t start_ns_;
  std::int64_t max_catch_up_ns_;
  std::int64_t previous_ns_;  // deadline of the previous message
  std::int64_t shift_ns_{0};
  std::uint64_t stalls_{0};
  std::int64_t max_late_ns_{0};
};
}  // namespace mavstack::replay
