#pragma once
// Deadline monitoring for the runtime's endpoints, in place of the DDS deadline QoS.
//
// Why not the QoS: Fast DDS 2.9 restarts a timer on the participant's event thread for every sample written
// or received under a deadline, i.e. one thread wake-up per sample and endpoint. At 1 kHz that was ~20 % of
// the stack's CPU and sat in the hops of the control chain (docs/BENCHMARKS.md). Here a sample only stores
// its time (one atomic exchange); one thread per participant sleeps until the earliest deadline that can
// expire, so it wakes about once per deadline period, not once per sample.
//
// Semantics as the DDS statuses: every whole period without a sample counts one miss. Monitoring starts
// with an endpoint's first sample (before it there is no period to miss). Times are the steady clock's.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace mavstack::dds {

/// One endpoint's deadline: written by the endpoint's threads (note_sample), checked by the monitor.
struct DeadlineWatch {
  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

  explicit DeadlineWatch(std::int64_t period) : period_ns(period) {}

  /// The time of a sample; returns true for the first one (the monitor must be told: it may be idle).
  bool note_sample(std::int64_t now_ns) { return last_ns.exchange(now_ns, std::memory_order_relaxed) == kNever; }

  const std::int64_t period_ns;
  std::atomic<std::int64_t> last_ns{kNever};
  std::atomic<std::uint64_t> misses{0};
  std::int64_t counted_until_ns{0};  // the monitor's: end of the last period counted as missed
};

/// Counts the whole periods without a sample up to now; returns when the next miss can happen (kNever
/// before the first sample).
std::int64_t check_deadline(DeadlineWatch& watch, std::int64_t now_ns);

/// Steady-clock time in ns, the clock of every DeadlineWatch.
std::int64_t deadline_clock_ns();

/// The thread that checks a participant's watches; started with the first watch.
class DeadlineMonitor {
 public:
  DeadlineMonitor() = default;
  DeadlineMonitor(const DeadlineMonitor&) = delete;
  DeadlineMonitor& operator=(const DeadlineMonitor&) = delete;
  ~DeadlineMonitor();

  void add(DeadlineWatch* watch);
  void remove(DeadlineWatch* watch);  // after it returns the monitor no longer touches the watch
  /// Records a sample on the watch, waking the monitor for its first one.
  void note_sample(DeadlineWatch& watch);

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<DeadlineWatch*> watches_;  // guarded by mutex_
  bool stop_{false};
  bool poked_{false};
  std::thread thread_;
};

/// An endpoint's deadline, watched by its participant's monitor for as long as this object lives; empty
/// (no deadline) until watch() is called. The monitor must outlive it.
class DeadlineRegistration {
 public:
  DeadlineRegistration() = default;
  DeadlineRegistration(const DeadlineRegistration&) = delete;
  DeadlineRegistration& operator=(const DeadlineRegistration&) = delete;
  ~DeadlineRegistration() {
    if (watch_) monitor_->remove(watch_.get());
  }

  void watch(DeadlineMonitor& monitor, std::int64_t period_ns) {
    monitor_ = &monitor;
    watch_ = std::make_unique<DeadlineWatch>(period_ns);
    monitor.add(watch_.get());
  }
  void note_sample() {
    if (watch_) monitor_->note_sample(*watch_);
  }
  std::uint64_t misses() const { return watch_ ? watch_->misses.load() : 0u; }

 private:
  DeadlineMonitor* monitor_{nullptr};
  std::unique_ptr<DeadlineWatch> watch_;
};
}  // namespace mavstack::dds
