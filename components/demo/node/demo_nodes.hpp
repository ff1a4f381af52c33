#pragma once
// DDS nodes of the demo: a 1 kHz IMU-like source and a latency monitor for any stamped topic.
#include <memory>
#include <string>

#include "mavstack/runtime/component.hpp"

namespace mavstack::demo {
struct DemoSourceConfig {
  double rate_hz{1000.0};        // publication rate (Hz), > 0
  std::uint64_t count{0};        // samples to publish; 0: until stopped
  int wait_for_readers{0};       // wait for this many matched readers before the first sample
  double wait_timeout_s{10.0};   // ... at most this long (s), > 0
};
DemoSourceConfig load_demo_source_config(const config::ConfigNode& node);
std::unique_ptr<runtime::Component> make_demo_source(const runtime::ComponentContext& ctx, const DemoSourceConfig& c);

struct LatencyMonitorConfig {
  std::string topic{"imu"};        // topic key of idl/topics.yaml
  double report_period_s{1.0};     // a log line per period (s), > 0
  double finish_after_idle_s{0.0}; // finished once samples stopped for this long (s); 0: never
  std::uint64_t expect_count{0};   // finished once this many arrived; 0: no target
};
LatencyMonitorConfig load_latency_monitor_config(const config::ConfigNode& node);
std::unique_ptr<runtime::Component> make_latency_monitor(const runtime::ComponentContext& ctx,
                                                         const LatencyMonitorConfig& c);
}  // namespace mavstack::demo
