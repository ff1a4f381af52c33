#pragma once
// Pure core of the latency monitor: per-sample bookkeeping of a stamped stream (count, sequence gaps,
// reordering, latency = arrival time - sample stamp). No DDS, no clock: times are arguments.
#include <cstdint>
#include <string>

#include "mavstack/common/latency_stats.hpp"

namespace mavstack::demo {
struct StreamSummary {
  std::uint64_t received{0};
  std::uint64_t lost{0};        // sequence numbers skipped (gaps), counting from seq 1
  std::uint64_t reordered{0};   // sequence number not above the previous one
  double rate_hz{0.0};          // received / span of arrival times
  LatencySummary latency_us;    // arrival - stamp (us)
};

class StreamMonitor {
 public:
  /// seq: header.seq (1, 2, ...); stamp_ns: header.stamp_ns; arrival_ns: the monitor's clock, same epoch.
  void on_sample(std::uint64_t seq, std::uint64_t stamp_ns, std::uint64_t arrival_ns);
  StreamSummary summary() const;
  void reset();

 private:
  LatencyStats latency_us_;
  std::uint64_t received_{0};
  std::uint64_t lost_{0};
  std::uint64_t reordered_{0};
  std::uint64_t last_seq_{0};
  std::uint64_t first_arrival_ns_{0};
  std::uint64_t last_arrival_ns_{0};
};

/// "imu: 1000.0 Hz, 5000 received, 0 lost, latency p50 41 us, p99 95 us, max 310 us"
std::string format_summary(const std::string& topic, const StreamSummary& s);
}  // namespace mavstack::demo
