#pragma once
// A lower-rate copy of a high-rate stream, for readers that need it seldom (the trajectory service needs
// the state only to answer a request): at 1 kHz each reader in another process costs a wake-up per
// sample, on 2 cores a measurable part of the loop's latency and CPU.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "mavstack/dds/endpoint.hpp"

namespace mavstack::dds {
/// Picks from a stream of stamps the first one in each period of the stamp clock (0, P, 2P, ...): the
/// picked samples depend on the stamps alone, so they are the same in lockstep and in real time, in any
/// deployment. Stamps that go back or repeat a picked period are not picked.
class StampDecimator {
 public:
  explicit StampDecimator(std::uint64_t period_ns) : period_ns_(period_ns) {
    if (period_ns == 0) throw std::invalid_argument("StampDecimator: period must be > 0");
  }
  bool take(std::uint64_t stamp_ns) {
    const std::uint64_t slot = stamp_ns / period_ns_;
    if (any_ && slot <= slot_) return false;
    any_ = true;
    slot_ = slot;
    return true;
  }

 private:
  std::uint64_t period_ns_;
  bool any_{false};
  std::uint64_t slot_{0};
};

/// Publishes on a catalog topic the first sample of each of its nominal periods (1 / rate_hz) of the
/// samples' stamps. Not thread-safe: one writing thread.
/// @throws std::runtime_error as Writer, std::invalid_argument if the topic has no nominal rate.
template <class T>
class DecimatedWriter {
 public:
  DecimatedWriter(Participant& participant, std::string_view topic_key)
      : writer_(participant, topic_key), decimator_(period_ns(writer_.topic())) {}
  /// Publishes a copy of `sample` if its stamp opens a new period; true if it did.
  bool offer(const T& sample) {
    if (!decimator_.take(sample.header().stamp_ns())) return false;
    T copy = sample;
    writer_.publish(copy);
    return true;
  }
  const Writer<T>& writer() const { return writer_; }

 private:
  static std::uint64_t period_ns(const TopicInfo& topic) {
    if (!(topic.rate_hz > 0.0)) throw std::invalid_argument("topic '" + topic.key + "' has no nominal rate to decimate to");
    return static_cast<std::uint64_t>(1e9 / topic.rate_hz + 0.5);
  }
  Writer<T> writer_;
  StampDecimator decimator_;
};
}  // namespace mavstack::dds
