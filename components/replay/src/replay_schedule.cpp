#include "mavstack/replay/replay_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace mavstack::replay {
namespace {
std::uint64_t time_of(const RecordedMessage& m) { return m.publish_time_ns != 0 ? m.publish_time_ns : m.log_time_ns; }
}  // namespace

std::vector<ScheduledMessage> make_schedule(const std::vector<RecordedMessage>& messages,
                                            const std::vector<std::string>& topics, double rate) {
  if (!std::isfinite(rate) || rate < 0.0) {
    throw std::invalid_argument("rate: expected a number >= 0, got " + std::to_string(rate));
  }
  const std::set<std::string> recorded = [&] {
    std::set<std::string> s;
    for (const RecordedMessage& m : messages) s.insert(m.topic);
    return s;
  }();
  for (const std::string& t : topics) {
    if (recorded.count(t) != 0) continue;
    std::string known;
    for (const std::string& r : recorded) known += (known.empty() ? "" : ", ") + r;
    throw std::invalid_argument("topic '" + t + "' is not in the recording (recorded: " +
                                (known.empty() ? "none" : known) + ")");
  }
  const std::set<std::string> selected(topics.begin(), topics.end());

  std::vector<ScheduledMessage> schedule;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    if (selected.empty() || selected.count(messages[i].topic) != 0) schedule.push_back({0, i});
  }
  std::stable_sort(schedule.begin(), schedule.end(), [&](const ScheduledMessage& a, const ScheduledMessage& b) {
    return time_of(messages[a.index]) < time_of(messages[b.index]);
  });
  if (schedule.empty() || rate == 0.0) return schedule;
  const std::uint64_t t0 = time_of(messages[schedule.front().index]);
  for (ScheduledMessage& s : schedule) {
    s.due_offset_ns = std::llround(static_cast<double>(time_of(messages[s.index]) - t0) / rate);
  }
  return schedule;
}
}  // namespace mavstack::replay
