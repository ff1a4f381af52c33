#include "mavstack/replay/replay_pacer.hpp"

#include <algorithm>
#include <stdexcept>

namespace mavstack::replay {
ReplayPacer::ReplayPacer(std::int64_t start_ns, std::int64_t max_catch_up_ns)
    : start_ns_(start_ns), max_catch_up_ns_(max_catch_up_ns), previous_ns_(start_ns) {
  if (max_catch_up_ns < 0) throw std::invalid_argument("max_catch_up_ns: must be >= 0");
}

std::int64_t ReplayPacer::deadline(std::int64_t due_offset_ns) const {
  return std::max(start_ns_ + shift_ns_ + due_offset_ns, previous_ns_);
}

void ReplayPacer::sent(std::int64_t deadline_ns, std::int64_t now_ns) {
  const std::int64_t late = now_ns - deadline_ns;
  max_late_ns_ = std::max(max_late_ns_, late);
  previous_ns_ = deadline_ns;
  if (late > max_catch_up_ns_) {
    shift_ns_ += late;
    previous_ns_ = now_ns;
    ++stalls_;
  }
}
}  // namespace mavstack::replay
