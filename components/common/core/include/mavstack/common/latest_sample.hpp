#pragma once
// Hand-over slot between a DDS reader thread and the thread that calls a component's core: the writer
// stores the newest value, the core thread reads it. A mutex is enough at 1 kHz and keeps it obviously
// correct; the critical section is a copy of a small struct.
#include <cstdint>
#include <mutex>
#include <optional>

namespace mavstack {
template <class T>
class LatestSample {
 public:
  void store(const T& value, std::uint64_t stamp_ns) {
    std::lock_guard<std::mutex> lock(mutex_);
    value_ = value;
    stamp_ns_ = stamp_ns;
    ++count_;
  }
  /// The newest value if one arrived and it is not older than max_age_ns at now_ns (both on stamp time).
  std::optional<T> fresh(std::uint64_t now_ns, std::uint64_t max_age_ns) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!value_ || stamp_ns_ + max_age_ns < now_ns) return std::nullopt;
    return value_;
  }
  std::optional<T> latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return value_;
  }
  std::uint64_t stamp_ns() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stamp_ns_;
  }
  std::uint64_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

 private:
  mutable std::mutex mutex_;
  std::optional<T> value_;
  std::uint64_t stamp_ns_{0};
  std::uint64_t count_{0};
};
}  // namespace mavstack
