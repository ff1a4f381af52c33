#pragma once
// Latency / interval statistics over a bounded window of samples: p50, p99, max, mean.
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
}  // namespace mavstack
