#pragma once
// Latency / interval statistics over a bounded window of samples: p50, p99, max, mean.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mavstack {
struct LatencySummary {
  std::size_t count{0};
  double mean{0.0};
  double p50{0.0};
  double p90{0.0};
  double p99{0.0};
  double max{0.0};
  double min{0.0};
};

/// Collects values (any unit) and summarizes them; percentiles by nearest rank.
class LatencyStats {
 public:
  explicit LatencyStats(std::size_t capacity = 1 << 20) : capacity_(capacity) { values_.reserve(1024); }
  void add(double value) {
    if (values_.size() < capacity_) values_.push_back(value);
    ++total_;
  }
  void clear() { values_.clear(); total_ = 0; }
  std::size_t size() const { return values_.size(); }
  std::uint64_t total() const { return total_; }
  LatencySummary summary() const;

 private:
  std::size_t capacity_;
  std::vector<double> values_;
  std::uint64_t total_{0};
};
/// Latencies in 1-us bins up to `range_ns` (larger ones land in the last bin; max_ns() keeps the exact
/// largest): constant memory and O(1) add for a component's whole lifetime at 1 kHz, percentiles at 1-us
/// resolution.
class LatencyHistogram {
 public:
  explicit LatencyHistogram(std::uint64_t range_ns = 20'000'000) : bins_(range_ns / 1000 + 1, 0) {}
  void add(std::uint64_t ns) {
    ++bins_[std::min<std::size_t>(ns / 1000, bins_.size() - 1)];
    ++count_;
    if (ns > max_ns_) max_ns_ = ns;
  }
  std::uint64_t count() const { return count_; }
  std::uint64_t max_ns() const { return max_ns_; }
  /// Nearest rank (the smallest bin holding at least q of the samples, 0 < q <= 1), as its upper edge
  /// in ns (never above max_ns(); max_ns(), an upper bound, if it is the last bin); 0 when empty.
  std::uint64_t percentile_ns(double q) const;

 private:
  std::vector<std::uint32_t> bins_;
  std::uint64_t count_{0};
  std::uint64_t max_ns_{0};
};
}  // namespace mavstack
