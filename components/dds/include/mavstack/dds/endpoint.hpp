#pragma once
// Typed writers and readers over a type-erased core (src/writer_core.cpp, src/reader_core.cpp hold the
// Fast DDS code).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "mavstack/dds/participant.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/msg/type_table.hpp"

namespace mavstack::dds {
struct EndpointOptions {
  std::string topic_suffix;  // appended to the DDS name: a second instance of a topic ("/echo", "/uav2")
  std::string qos_profile;   // overrides the catalog's profile (tests, tuning); empty: catalog
  // Reader: samples from another participant on this host come through its shared-memory transport, not
  // Fast DDS data-sharing, which delivers each reader on its own thread. Readers of one participant set
  // so get the samples of one writing participant in the order it wrote them, across topics (one port,
  // one receive thread). Same-process delivery (LocalRoute) is unaffected.
  bool in_write_order{false};
  // Reader: the first callback that runs in a DDS listener thread moves that thread one SCHED_FIFO priority
  // below its own (the process's, which it inherited), so that this reader's work waits for a control
  // chain that shares its CPU; once per thread, and only a thread at SCHED_FIFO above 1. Callbacks in a
  // writer's thread (same-process delivery, in_local_delivery()) leave that thread as it is.
  bool listener_below_process_priority{false};
};

struct SampleInfo {
  std::uint64_t source_timestamp_ns{0};     // DDS write time (writer's clock)
  std::uint64_t reception_timestamp_ns{0};  // DDS reception time
};

/// Now on the clock of SampleInfo's timestamps (the DDS implementation's, the host's realtime clock).
std::uint64_t dds_clock_now_ns();

/// True while the calling thread runs reader callbacks for a writer of the same participant (components
/// composed in one process call each other in the writer's thread), false in a DDS listener thread.
bool in_local_delivery();

struct EndpointCounters {
  std::uint64_t samples{0};          // written or received
  std::uint64_t deadline_misses{0};  // offered / requested deadline missed
  std::uint64_t lost{0};             // reader: samples known lost (sequence gaps reported by DDS)
  std::uint64_t incompatible_qos{0};
};

namespace detail {
class WriterCore {
 public:
  WriterCore(Participant& participant, std::string_view topic_key, const msg::TypeEntry& type,
             const EndpointOptions& options);
  ~WriterCore();
  bool write(const void* sample);
  int matched() const;
  bool wait_for_matched(int count, double timeout_s) const;
  const TopicInfo& topic() const;
  const std::string& dds_name() const;
  EndpointCounters counters() const;
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

class ReaderCore {
 public:
  using Callback = std::function<void(const void* sample, const SampleInfo& info)>;
  ReaderCore(Participant& participant, std::string_view topic_key, const msg::TypeEntry& type,
             const EndpointOptions& options, Callback callback);
  ~ReaderCore();
  int matched() const;
  bool wait_for_matched(int count, double timeout_s) const;
  const TopicInfo& topic() const;
  const std::string& dds_name() const;
  EndpointCounters counters() const;
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};
}  // namespace detail

/// Writes T on a catalog topic with the topic's QoS. write() is thread-safe.
/// @throws std::runtime_error naming topic and entity if creation fails, or if T is not the topic's type.
template <class T>
class Writer {
 public:
  Writer(Participant& participant, std::string_view topic_key, const EndpointOptions& options = {})
      : core_(participant, topic_key, msg::type_entry<T>(), options) {}
  bool write(const T& sample) { return core_.write(&sample); }
  /// Numbers the sample (header.seq = 1, 2, ...) and writes it.
  bool publish(T& sample) {
    sample.header().seq(++seq_);
    return core_.write(&sample);
  }
  int matched() const { return core_.matched(); }
  /// Waits for `count` matched readers: discovery can take seconds, so never sleep instead.
  bool wait_for_matched(int count, double timeout_s) const { return core_.wait_for_matched(count, timeout_s); }
  const TopicInfo& topic() const { return core_.topic(); }
  EndpointCounters counters() const { return core_.counters(); }

 private:
  detail::WriterCore core_;
  std::uint64_t seq_{0};
};

/// Calls `callback` for every received sample of a catalog topic: on the DDS listener thread, or, for a writer
/// of the same participant on a volatile topic, in the writer's thread before its write() returns (see
/// LocalRoute in src/local_route.hpp). Callbacks of one reader never run concurrently.
template <class T>
class Reader {
 public:
  using Callback = std::function<void(const T&, const SampleInfo&)>;
  Reader(Participant& participant, std::string_view topic_key, Callback callback,
         const EndpointOptions& options = {})
      : core_(participant, topic_key, msg::type_entry<T>(), options,
              [cb = std::move(callback)](const void* sample, const SampleInfo& info) {
                cb(*static_cast<const T*>(sample), info);
              }) {}
  int matched() const { return core_.matched(); }
  bool wait_for_matched(int count, double timeout_s) const { return core_.wait_for_matched(count, timeout_s); }
  const TopicInfo& topic() const { return core_.topic(); }
  EndpointCounters counters() const { return core_.counters(); }

 private:
  detail::ReaderCore core_;
};
}  // namespace mavstack::dds
