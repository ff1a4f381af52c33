#include "mavstack/demo/stream_monitor.hpp"

#include <cstdio>

namespace mavstack::demo {
void StreamMonitor::on_sample(std::uint64_t seq, std::uint64_t stamp_ns, std::uint64_t arrival_ns) {
  if (received_ == 0) {
    first_arrival_ns_ = arrival_ns;
    lost_ += seq > 1 ? seq - 1 : 0;  // sequences start at 1: what came before the first arrival was lost
  } else if (seq <= last_seq_) {
    ++reordered_;
  } else if (seq > last_seq_ + 1) {
    lost_ += seq - last_seq_ - 1;
  }
  if (seq > last_seq_) last_seq_ = seq;
  ++received_;
  last_arrival_ns_ = arrival_ns;
  // Signed: a stamp slightly ahead of the monitor's clock would otherwise wrap around.
  latency_us_.add(static_cast<double>(static_cast<std::int64_t>(arrival_ns - stamp_ns)) * 1e-3);
}

StreamSummary StreamMonitor::summary() const {
  StreamSummary s;
  s.received = received_;
  s.lost = lost_;
  s.reordered = reordered_;
  if (received_ > 1 && last_arrival_ns_ > first_arrival_ns_) {
    s.rate_hz = static_cast<double>(received_ - 1) / (static_cast<double>(last_arrival_ns_ - first_arrival_ns_) * 1e-9);
  }
  s.latency_us = latency_us_.summary();
  return s;
}

void StreamMonitor::reset() { *this = StreamMonitor(); }

std::string format_summary(const std::string& topic, const StreamSummary& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: %.1f Hz, %llu received, %llu lost, %llu reordered, latency p50 %.1f us, p99 %.1f us, max %.1f us",
                topic.c_str(), s.rate_hz, static_cast<unsigned long long>(s.received),
                static_cast<unsigned long long>(s.lost), static_cast<unsigned long long>(s.reordered),
                s.latency_us.p50, s.latency_us.p99, s.latency_us.max);
  return buf;
}
}  // namespace mavstack::demo
