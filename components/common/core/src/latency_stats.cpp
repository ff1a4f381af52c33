#include "mavstack/common/latency_stats.hpp"

#include <algorithm>
#include <cmath>

namespace mavstack {
LatencySummary LatencyStats::summary() const {
  LatencySummary s;
  s.count = values_.size();
  if (values_.empty()) return s;
  std::vector<double> sorted = values_;
  std::sort(sorted.begin(), sorted.end());
  // Nearest rank: the smallest value with at least q of the samples at or below it.
  const auto rank = [&](double q) {
    const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
    return sorted[std::min(sorted.size() - 1, k == 0 ? 0 : k - 1)];
  };
  double sum = 0.0;
  for (double v : sorted) sum += v;
  s.mean = sum / static_cast<double>(sorted.size());
  s.p50 = rank(0.50);
  s.p90 = rank(0.90);
  s.p99 = rank(0.99);
  s.min = sorted.front();
  s.max = sorted.back();
  return s;
}

std::uint64_t LatencyHistogram::percentile_ns(double q) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen < std::max<std::uint64_t>(rank, 1)) continue;
    return i + 1 == bins_.size() ? max_ns_ : std::min<std::uint64_t>((i + 1) * 1000, max_ns_);
  }
  return max_ns_;
}
}  // namespace mavstack
