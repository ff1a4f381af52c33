#pragma once
// One DomainParticipant per process, created from a named participant profile of the mavstack XML
// profiles file. No Fast DDS header here: including them costs seconds per translation unit.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mavstack::dds {
struct ParticipantOptions {
  int domain_id{-1};                          // -1: default_domain_id()
  std::string name{"mavstack"};               // shown in discovery and in QoS reports
  std::string profile{"mavstack_localhost"};  // participant profile in the XML file
  std::string qos_file;                       // empty: default_qos_file()
};

/// $MAVSTACK_QOS_FILE if set, else qos/mavstack_profiles.xml of paths::data_dir() (the installed
/// share/mavstack, or deploy/ through the build tree). @throws std::runtime_error if there is no data folder.
std::string default_qos_file();
/// $MAVSTACK_DOMAIN_ID if set (0..232), else 0.
int default_domain_id();

/// The effective QoS of a topic's writer and reader (profile from the XML file plus the rate-derived
/// deadline), e.g. "{reliability: BEST_EFFORT, durability: VOLATILE, deadline: 20 ms (runtime),
/// history: KEEP_LAST 1}" ("(runtime)": monitored by the runtime's DeadlineMonitor, not a DDS QoS).
/// @throws std::runtime_error if the file or the profile cannot be loaded.
struct TopicInfo;
std::string describe_topic_qos(const TopicInfo& topic, const std::string& qos_file = {});

/// The transport latency one reader saw: DDS reception time minus the writer's source timestamp, over the
/// samples that came through DDS from another participant (same-participant deliveries take no time).
struct ReceptionLatency {
  std::string topic;  // DDS topic name
  std::uint64_t count{0};
  std::uint64_t p50_ns{0}, p99_ns{0}, max_ns{0};  // 1-us bins: percentiles are bin upper edges
};

/// A QoS incompatibility seen by one of this participant's endpoints, with both sides' settings.
struct QosProblem {
  std::string topic;
  std::string policy;       // e.g. "RELIABILITY"
  std::string local;        // this side's settings
  std::string remote;       // the other side's settings as discovered ("unknown" if not yet discovered)
  std::string text;         // the full report, as logged
};

class Participant {
 public:
  /// @throws std::runtime_error naming the file, profile or domain that failed.
  explicit Participant(const ParticipantOptions& options = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  int domain_id() const;
  const std::string& name() const;
  const std::string& qos_file() const;
  /// Number of remote participants currently discovered.
  int discovered_participants() const;
  /// Incompatible-QoS reports so far (also logged as errors when they happen).
  std::vector<QosProblem> qos_problems() const;
  /// This participant's writers on catalog topics (no suffix) with fewer than `count` matched readers of
  /// another DDS implementation (by the vendor id in the reader's GUID), sorted. Such a reader is an
  /// observer like the Cyclone DDS recorder: it has seen the writer once it matched it, but the writer
  /// sends to it only once this side has matched it too, which can come later.
  std::vector<std::string> writers_short_of_foreign_readers(int count) const;
  /// Waits until no writer is short of `count` foreign readers; returns those still short at the timeout.
  std::vector<std::string> wait_for_foreign_readers(int count, double timeout_s) const;
  /// Every current reader's reception latency (readers with no sample from another participant too).
  std::vector<ReceptionLatency> reception_latencies() const;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};
}  // namespace mavstack::dds
