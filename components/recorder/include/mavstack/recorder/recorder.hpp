#pragma once
// The recorder: a Cyclone DDS participant (an RTPS implementation independent of the stack's Fast DDS)
// that subscribes to the stack's topics and writes every sample, as received, to an MCAP file.
// No DDS header leaks out of here: `mav record` and `mav fly --record` only see this class.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "mavstack/recorder/mcap_writer.hpp"
#include "mavstack/recorder/scene_channels.hpp"

namespace mavstack::recorder {

struct RecorderOptions {
  int domain_id = 0;
  std::vector<std::string> topics;  // topic keys of idl/topics.yaml; empty: every topic of the catalog
  /// Cyclone XML configuration file; empty: $MAVSTACK_CYCLONE_CONFIG, else
  /// cyclonedds/localhost.xml of paths::data_dir().
  std::string cyclone_config;
  McapWriterOptions mcap;
  /// Also write the derived channels for Foxglove's 3-D panel (scene_channels.hpp) of the recorded sources.
  bool scene = true;
  SceneOptions scene_options;
};

struct TopicCount {
  std::string topic;     // key, e.g. "imu"
  std::string dds_name;  // e.g. "mavstack/imu"
  uint64_t messages = 0;
  uint32_t writers = 0;  // DDS writers matched now
  uint32_t writers_total = 0;  // ... and ever
};

/// One MCAP channel per topic: schema = msg::self_contained_idl(family) ("omgidl", `::` type name),
/// messages = the CDR sample with its 4-byte encapsulation header ("cdr"),
/// log time = receive time (CLOCK_REALTIME ns, taken when the sample is taken from the reader),
/// publish time = the sample's DDS source timestamp (the writer's clock; Fast DDS: CLOCK_REALTIME).
/// Reader QoS follows the topic's effective QoS (deploy/qos/mavstack_profiles.xml): best effort where the
/// stack's writers are best effort (control, sensor, telemetry), reliable (+ transient local for latched)
/// elsewhere; deep keep-last histories so that a burst is not dropped by the recorder.
/// Derived channels (scene_channels.hpp) follow the sample they come from, with its log and publish time;
/// their channel metadata names it ("derived_from": topic key).
class Recorder {
 public:
  /// Creates the file and the DDS entities. @throws std::invalid_argument (unknown topic),
  /// std::runtime_error (Cyclone error, named), std::system_error (file).
  Recorder(const std::string& mcap_path, const RecorderOptions& options);
  /// stop(), errors swallowed.
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Records on a thread of its own until stop().
  void start();
  /// Records on the calling thread until `stop` is set, `duration_s` (> 0) has passed or `max_messages`
  /// (> 0) were recorded in total; then closes the file.
  void run(const std::atomic<bool>& stop, double duration_s = 0.0, uint64_t max_messages = 0);
  /// Stops the thread of start() (if any), takes what is left, writes the summary and closes the file.
  void stop();

  /// Writers the recorder's reader of `topic_key` matches now (0 for a topic not recorded). A client that
  /// must not lose its first samples (e.g. `mav fly --record` before a request) waits for this to be > 0.
  uint32_t matched_writers(const std::string& topic_key) const;
  /// Waits until every topic in `topic_keys` has a matched writer; false on timeout.
  bool wait_for_writers(const std::vector<std::string>& topic_keys, double timeout_s) const;
  /// Messages recorded per topic so far, with matched writers (thread-safe). DDS samples only.
  std::vector<TopicCount> counts() const;
  /// Messages written to the derived channels so far (thread-safe).
  uint64_t derived_messages() const;
  /// Total bytes the file has once closed (0 before).
  uint64_t file_size() const { return file_size_; }
  /// CPU time (s) the recording loop's thread has used so far: taking samples, deriving the scene channels,
  /// compressing and writing (not Cyclone's own receive threads). Complete once stopped.
  double record_thread_cpu_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::thread thread_;
  std::atomic<bool> thread_stop_{false};
  uint64_t file_size_ = 0;
  std::vector<TopicCount> final_counts_;  // counts() once the participant is gone
};
}  // namespace mavstack::recorder
