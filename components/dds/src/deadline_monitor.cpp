#include "mavstack/dds/deadline_monitor.hpp"

#include <algorithm>
#include <chrono>

namespace mavstack::dds {
std::int64_t check_deadline(DeadlineWatch& watch, std::int64_t now_ns) {
  const std::int64_t last = watch.last_ns.load(std::memory_order_relaxed);
  if (last == DeadlineWatch::kNever) return DeadlineWatch::kNever;
  const std::int64_t base = std::max(last, watch.counted_until_ns);
  if (now_ns - base < watch.period_ns) return base + watch.period_ns;
  const std::int64_t periods = (now_ns - base) / watch.period_ns;
  watch.misses.fetch_add(static_cast<std::uint64_t>(periods), std::memory_order_relaxed);
  watch.counted_until_ns = base + periods * watch.period_ns;
  return watch.counted_until_ns + watch.period_ns;
}

std::int64_t deadline_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

DeadlineMonitor::~DeadlineMonitor() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void DeadlineMonitor::add(DeadlineWatch* watch) {
  std::lock_guard<std::mutex> lock(mutex_);
  watches_.push_back(watch);
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
}

void DeadlineMonitor::remove(DeadlineWatch* watch) {
  std::lock_guard<std::mutex> lock(mutex_);  // the monitor checks only with the mutex held
  watches_.erase(std::remove(watches_.begin(), watches_.end(), watch), watches_.end());
}

void DeadlineMonitor::note_sample(DeadlineWatch& watch) {
  if (!watch.note_sample(deadline_clock_ns())) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    poked_ = true;
  }
  cv_.notify_all();
}

void DeadlineMonitor::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    std::int64_t next = DeadlineWatch::kNever;
    const std::int64_t now = deadline_clock_ns();
    for (DeadlineWatch* w : watches_) next = std::min(next, check_deadline(*w, now));
    poked_ = false;
    const auto woken = [this] { return stop_ || poked_; };
    if (next == DeadlineWatch::kNever) {
      cv_.wait(lock, woken);
    } else {
      cv_.wait_until(lock, std::chrono::steady_clock::time_point(std::chrono::nanoseconds(next)), woken);
    }
  }
}
}  // namespace mavstack::dds
