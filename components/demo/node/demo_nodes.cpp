#include "demo_nodes.hpp"

#include <atomic>
#include <mutex>
#include <thread>

#include "mavstack/common/clock.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/demo/imu_signal.hpp"
#include "mavstack/demo/stream_monitor.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/header.h"
#include "mavstack/msg/sensors.h"

namespace mavstack::demo {
DemoSourceConfig load_demo_source_config(const config::ConfigNode& node) {
  DemoSourceConfig c;
  node.reject_unknown_keys({"rate_hz", "count", "wait_for_readers", "wait_timeout_s"});
  node.read_optional("rate_hz", &c.rate_hz);
  node.read_optional("count", &c.count);
  node.read_optional("wait_for_readers", &c.wait_for_readers);
  node.read_optional("wait_timeout_s", &c.wait_timeout_s);
  node.check(c.rate_hz > 0.0 && c.rate_hz <= 20000.0, "rate_hz", "must be in (0, 20000]");
  node.check(c.wait_for_readers >= 0, "wait_for_readers", "must be >= 0");
  node.check(c.wait_timeout_s > 0.0, "wait_timeout_s", "must be > 0");
  return c;
}

LatencyMonitorConfig load_latency_monitor_config(const config::ConfigNode& node) {
  LatencyMonitorConfig c;
  node.reject_unknown_keys({"topic", "report_period_s", "finish_after_idle_s", "expect_count"});
  node.read_optional("topic", &c.topic);
  node.read_optional("report_period_s", &c.report_period_s);
  node.read_optional("finish_after_idle_s", &c.finish_after_idle_s);
  node.read_optional("expect_count", &c.expect_count);
  std::string known;
  for (const auto& t : dds::TopicCatalog::builtin().topics()) known += (known.empty() ? "" : ", ") + t.key;
  node.check(dds::TopicCatalog::builtin().find(c.topic) != nullptr, "topic",
             "unknown topic '" + c.topic + "' (known: " + known + ")");
  node.check(c.report_period_s > 0.0, "report_period_s", "must be > 0");
  node.check(c.finish_after_idle_s >= 0.0, "finish_after_idle_s", "must be >= 0");
  return c;
}

namespace {
/// Publishes ImuSample on `imu` at rate_hz, stamped with this host's monotonic clock (it is a time source).
///   writes: imu (msg::ImuSample)
class DemoSourceNode : public runtime::Component {
 public:
  DemoSourceNode(const runtime::ComponentContext& ctx, const DemoSourceConfig& c)
      : name_(ctx.instance_name), config_(c), writer_(ctx.participant, "imu") {}
  ~DemoSourceNode() override { stop(); }

  void start() override {
    thread_ = std::thread([this] { run(); });
  }
  void stop() override {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"published", published_.load()}};
    h.finished = done_.load();
    return h;
  }

 private:
  void run() {
    if (config_.wait_for_readers > 0 && !writer_.wait_for_matched(config_.wait_for_readers, config_.wait_timeout_s)) {
      log::warn(name_, "no reader matched within " + std::to_string(config_.wait_timeout_s) + " s; publishing anyway");
    }
    const auto period_ns = static_cast<std::uint64_t>(1e9 / config_.rate_hz);
    const std::uint64_t t0 = clock::now_ns();
    std::uint64_t next = t0;
    msg::ImuSample sample;
    while (running_ && (config_.count == 0 || published_ < config_.count)) {
      clock::sleep_until_ns(next);
      const std::uint64_t now = clock::now_ns();
      const ImuValue v = imu_signal(static_cast<double>(now - t0) * 1e-9);
      sample.header().stamp_ns(now);
      sample.header().sample_stamp_ns(now);
      sample.gyro_B({v.gyro_B.x(), v.gyro_B.y(), v.gyro_B.z()});
      sample.accel_B({v.accel_B.x(), v.accel_B.y(), v.accel_B.z()});
      writer_.publish(sample);
      ++published_;
      next += period_ns;
      if (now > next + 100 * period_ns) next = now;  // after a long stall, do not burst to catch up
    }
    done_ = true;
  }

  std::string name_;
  DemoSourceConfig config_;
  dds::Writer<msg::ImuSample> writer_;
  std::atomic<bool> running_{true};
  std::atomic<bool> done_{false};
  std::atomic<std::uint64_t> published_{0};
  std::thread thread_;
};

/// Measures any stamped topic: rate, losses (sequence gaps), latency = arrival - header.stamp_ns.
///   reads: the configured topic (any mavstack type)
class LatencyMonitorNode : public runtime::Component {
 public:
  LatencyMonitorNode(const runtime::ComponentContext& ctx, const LatencyMonitorConfig& c)
      : name_(ctx.instance_name),
        config_(c),
        type_(*msg::find_type(dds::TopicCatalog::builtin().get(c.topic).type)),
        reader_(ctx.participant, c.topic, type_, {}, [this](const void* sample, const dds::SampleInfo&) {
          const std::uint64_t arrival = clock::now_ns();
          const msg::StampHeader& h = type_.header_of(sample);
          std::lock_guard<std::mutex> lock(mutex_);
          window_.on_sample(h.seq(), h.stamp_ns(), arrival);
          total_.on_sample(h.seq(), h.stamp_ns(), arrival);
          last_arrival_ns_ = arrival;
        }) {}
  ~LatencyMonitorNode() override { stop(); }

  void start() override {
    started_ns_ = clock::now_ns();
    thread_ = std::thread([this] { report_loop(); });
  }
  void stop() override {
    if (!running_.exchange(false)) return;
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(mutex_);
    log::info(name_, "total " + format_summary(config_.topic, total_.summary()));
  }
  runtime::ComponentHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    const StreamSummary s = total_.summary();
    runtime::ComponentHealth h;
    h.message = format_summary(config_.topic, s);
    h.counters = {{"received", s.received},
                  {"lost", s.lost},
                  {"reordered", s.reordered},
                  {"latency_p50_ns", static_cast<std::uint64_t>(s.latency_us.p50 * 1e3)},
                  {"latency_p99_ns", static_cast<std::uint64_t>(s.latency_us.p99 * 1e3)},
                  {"latency_max_ns", static_cast<std::uint64_t>(s.latency_us.max * 1e3)}};
    const std::uint64_t now = clock::now_ns();
    const bool idle = config_.finish_after_idle_s > 0.0 && s.received > 0 &&
                      static_cast<double>(now - last_arrival_ns_) * 1e-9 > config_.finish_after_idle_s;
    h.finished = idle || (config_.expect_count > 0 && s.received >= config_.expect_count);
    return h;
  }

 private:
  void report_loop() {
    const auto period_ns = static_cast<std::uint64_t>(config_.report_period_s * 1e9);
    std::uint64_t next = started_ns_ + period_ns;
    while (running_) {
      const std::uint64_t now = clock::now_ns();
      if (now < next) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      next += period_ns;
      std::lock_guard<std::mutex> lock(mutex_);
      const StreamSummary s = window_.summary();
      if (s.received > 0) log::info(name_, format_summary(config_.topic, s));
      window_.reset();
    }
  }

  std::string name_;
  LatencyMonitorConfig config_;
  const msg::TypeEntry& type_;
  mutable std::mutex mutex_;
  StreamMonitor window_;
  StreamMonitor total_;
  std::uint64_t last_arrival_ns_{0};
  std::uint64_t started_ns_{0};
  std::atomic<bool> running_{true};
  std::thread thread_;
  dds::detail::ReaderCore reader_;  // last: destroyed first, so no callback sees a dead member
};
}  // namespace

std::unique_ptr<runtime::Component> make_demo_source(const runtime::ComponentContext& ctx, const DemoSourceConfig& c) {
  return std::make_unique<DemoSourceNode>(ctx, c);
}
std::unique_ptr<runtime::Component> make_latency_monitor(const runtime::ComponentContext& ctx,
                                                         const LatencyMonitorConfig& c) {
  return std::make_unique<LatencyMonitorNode>(ctx, c);
}
}  // namespace mavstack::demo
