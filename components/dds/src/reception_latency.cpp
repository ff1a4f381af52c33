// The reception latency of every reader: its histogram of DDS deliveries from other participants.
#include <algorithm>

#include "reader_core.hpp"

namespace mavstack::dds {
std::vector<ReceptionLatency> Participant::reception_latencies() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<ReceptionLatency> out;
  for (const detail::ReaderCore::Impl* r : impl_->readers) {
    std::lock_guard<std::mutex> l(r->latency_mutex);
    out.push_back({r->dds_name, r->latency.count(), r->latency.percentile_ns(0.50), r->latency.percentile_ns(0.99),
                   r->latency.max_ns()});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.topic < b.topic; });
  return out;
}
}  // namespace mavstack::dds
