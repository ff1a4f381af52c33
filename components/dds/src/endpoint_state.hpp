#pragma once
// What writer and reader cores share: the topic checked against the type, the matched count to wait on,
// the counters, and the topic's deadline.
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string_view>

#include "mavstack/dds/deadline_monitor.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/msg/type_table.hpp"
#include "participant_impl.hpp"

namespace mavstack::dds::detail {
// Shared by writer and reader: matched count with a condition variable to wait on.
struct MatchState {
  mutable std::mutex mutex;
  mutable std::condition_variable cv;
  int matched{0};
  std::atomic<std::uint64_t> samples{0}, lost{0}, incompatible{0};
  DeadlineRegistration deadline;  // empty: the topic has none

  void set(int count) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      matched = count;
    }
    cv.notify_all();
  }
  int get() const {
    std::lock_guard<std::mutex> lock(mutex);
    return matched;
  }
  bool wait(int count, double timeout_s) const {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return matched >= count; });
  }
  EndpointCounters counters() const {
    return EndpointCounters{samples.load(), deadline.misses(), lost.load(), incompatible.load()};
  }
};

inline const TopicInfo& checked_topic(std::string_view key, const msg::TypeEntry& type) {
  const TopicInfo& info = TopicCatalog::builtin().get(key);
  if (info.type != type.name) {
    throw std::runtime_error("topic '" + info.key + "' carries " + info.type + ", not " + type.name);
  }
  return info;
}

// The topic's deadline is monitored by the participant's DeadlineMonitor, not set as DDS QoS: Fast DDS
// restarts its deadline timer on the event thread for every sample (deadline_monitor.hpp).
inline void watch_deadline(Participant::Impl& p, const TopicInfo& info, MatchState& state) {
  if (info.deadline_s() > 0.0) state.deadline.watch(p.deadlines, std::llround(info.deadline_s() * 1e9));
}
}  // namespace mavstack::dds::detail
