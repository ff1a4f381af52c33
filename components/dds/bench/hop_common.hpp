#pragma once
// What the two implementations of hop_latency_bench share: the run parameters, the publish loop and the
// subscriber's recorder. Both sides run this exact code, so only the DDS layer under it differs.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "mavstack/common/clock.hpp"
#include "mavstack/msg/sensors.h"

namespace mavstack::bench {
struct HopConfig {
  int domain_id{0};
  std::string qos_file;             // the mavstack XML profiles file (or its data-sharing-off copy)
  std::string participant_profile;  // e.g. "mavstack_localhost"
  std::string topic_name;           // DDS name, e.g. "mavstack/imu"
  std::string qos_profile;          // data_writer / data_reader profile, e.g. "control"
  double rate_hz{1000.0};
  int warmup{200};                  // samples published first and not counted
  int count{5000};                  // samples counted
  int tail{50};                     // sent after the counted ones so a lost last sample does not stall the reader
  double match_timeout_s{10.0};
};

/// How long a subscriber waits for the samples once matched: the publishing time plus slack.
inline double receive_timeout_s(const HopConfig& c) { return (c.warmup + c.count + c.tail) / c.rate_hz + 10.0; }
constexpr double kIdleTimeoutS = 2.0;  // no sample for this long after samples flowed: the publisher is gone

/// Blocks until the subscriber process says its reader matched; false on timeout or if it died.
using PeerReady = std::function<bool()>;

/// Publishes seq 1..warmup+count+tail at rate_hz on absolute deadlines, stamping each sample just before
/// `write`. Falls back onto the schedule instead of bursting when a wake-up came more than a period late.
template <class Write>
void publish_loop(const HopConfig& c, Write&& write) {
  msg::ImuSample sample;
  sample.accel_B({0.0, 0.0, 9.81});
  const auto period_ns = static_cast<std::uint64_t>(1e9 / c.rate_hz);
  const auto total = static_cast<std::uint64_t>(c.warmup + c.count + c.tail);
  std::uint64_t next = clock::now_ns() + period_ns;
  for (std::uint64_t seq = 1; seq <= total; ++seq) {
    clock::sleep_until_ns(next);
    const std::uint64_t now = clock::now_ns();
    next = now > next + period_ns ? now + period_ns : next + period_ns;
    sample.header().seq(seq);
    sample.header().sample_stamp_ns(now);
    sample.header().stamp_ns(now);
    write(sample);
  }
}

/// Subscriber side: one-hop latency per counted seq (duplicates ignored), done once the last one or a later
/// one arrived. on_sample runs on the DDS listener thread; `now_ns` must be read first thing there.
class HopRecorder {
 public:
  explicit HopRecorder(const HopConfig& c)
      : first_(static_cast<std::uint64_t>(c.warmup) + 1),
        last_(static_cast<std::uint64_t>(c.warmup + c.count)),
        latency_ns_(static_cast<std::size_t>(c.count), kMissing) {}

  void on_sample(std::uint64_t now_ns, const msg::StampHeader& header) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_rx_ns_ = now_ns;
    const std::uint64_t seq = header.seq();
    if (seq >= first_ && seq <= last_) {
      std::uint64_t& slot = latency_ns_[seq - first_];
      if (slot == kMissing) slot = now_ns - header.stamp_ns();
    }
    if (seq >= last_ && !done_) {
      done_ = true;
      cv_.notify_all();
    }
  }

  /// Until done, `timeout_s` overall, or `idle_s` without a sample once samples flowed (publisher gone).
  void wait_done(double timeout_s, double idle_s) {
    const std::uint64_t deadline = clock::now_ns() + static_cast<std::uint64_t>(timeout_s * 1e9);
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done_) {
      cv_.wait_for(lock, std::chrono::milliseconds(100));
      const std::uint64_t now = clock::now_ns();
      if (now >= deadline) return;
      if (last_rx_ns_ != 0 && now > last_rx_ns_ + static_cast<std::uint64_t>(idle_s * 1e9)) return;
    }
  }

  /// "result <received> <count> <latency_ns>..." (received seqs only, in seq order).
  std::string result_line() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string values;
    std::size_t received = 0;
    for (std::uint64_t v : latency_ns_) {
      if (v == kMissing) continue;
      ++received;
      values += ' ' + std::to_string(v);
    }
    return "result " + std::to_string(received) + ' ' + std::to_string(latency_ns_.size()) + values + '\n';
  }

 private:
  static constexpr std::uint64_t kMissing = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t first_, last_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::uint64_t> latency_ns_;
  std::uint64_t last_rx_ns_{0};
  bool done_{false};
};

// The bare Fast DDS side (bare_fastdds_hop.cpp). Both throw std::runtime_error naming what failed.
/// Returns false if the reader did not match within match_timeout_s or the peer never got ready.
bool run_bare_publisher(const HopConfig& c, const PeerReady& peer_ready);
/// Calls `ready` once its reader matched, then records until done; false if it never matched.
bool run_bare_subscriber(const HopConfig& c, HopRecorder& recorder, const std::function<void()>& ready);
/// A ring's first stage: publishes on `out_topic` and records each sample's return on `in_topic` (the
/// whole ring). Waits for `out_readers` readers of `out_topic`. False if its endpoints did not match or the
/// relays never got ready.
bool run_bare_ring_source(const HopConfig& c, const std::string& out_topic, const std::string& in_topic,
                          HopRecorder& recorder, const PeerReady& peers_ready, int out_readers = 1);
/// A ring's later stage: writes every sample of `in_topic` unchanged on `out_topic`, recording the latency
/// from the source up to it. With `join_topics`, sample k goes out once sample k (by seq) has also come on
/// each of them, whichever arrives last. Waits for `out_readers` readers of `out_topic`; calls `ready` once
/// all its endpoints matched.
bool run_bare_relay(const HopConfig& c, const std::string& in_topic, const std::string& out_topic,
                    HopRecorder& recorder, const std::function<void()>& ready,
                    const std::vector<std::string>& join_topics = {}, int out_readers = 1);
}  // namespace mavstack::bench
