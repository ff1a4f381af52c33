#pragma once
// The recorder's derived channels: Foxglove's 3-D panel schemas computed from recorded samples. DDS-free:
// it takes the samples' CDR bytes as recorded, decodes the few topics it needs with the generated types,
// and returns Foxglove messages' CDR for the recorder to write next to the sample they came from.
//
//   topic                           schema                      from                  rate
//   mavstack/scene/tf/truth         foxglove::FrameTransform    ground_truth          50 Hz (stamps)
//   mavstack/scene/tf/estimate      foxglove::FrameTransform    vehicle_state         50 Hz
//   mavstack/scene/reference        foxglove::SceneUpdate       controller_reference  50 Hz
//   mavstack/scene/trajectory       foxglove::SceneUpdate       trajectory            each trajectory
//   mavstack/scene/trajectory_poses foxglove::PosesInFrame      trajectory            each trajectory
//   mavstack/scene/vehicle          foxglove::SceneUpdate       ground_truth          once (frame-locked)
//   mavstack/scene/tracking_error   mavstack::scene::ErrorVector ground_truth - controller_reference, 50 Hz
//   mavstack/scene/estimator_error  mavstack::scene::ErrorVector vehicle_state - ground_truth, 50 Hz, 3 sigma
// The error channels pair the two topics' samples of one stamp (the decimated windows' first stamps, the
// same on every 1 kHz topic of a step); a window whose sample of either topic was not recorded has none.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mavstack::recorder {

struct SceneOptions {
  std::uint64_t period_ns = 20'000'000;  // decimation of the 1 kHz sources: first sample of each 20 ms
  double line_step_s = 0.02;             // trajectory line: a point every 20 ms of trajectory time
  double pose_step_s = 0.2;              // trajectory poses: one every 200 ms
  double body_size_m = 0.2;              // the vehicle marker's radius (m); the layout is not recorded
};

struct SceneChannel {
  std::string topic;        // MCAP channel topic
  std::string type;         // Foxglove type, e.g. "FrameTransform" (schema "foxglove::FrameTransform")
  std::string source;       // topic key it is derived from (idl/topics.yaml)
  std::string second_source;  // ... and the other one an error channel pairs it with (empty: none)
};

/// Every derived channel, in a fixed order (the index is DerivedMessage::channel).
const std::vector<SceneChannel>& scene_channels();

struct DerivedMessage {
  std::size_t channel;              // index into scene_channels()
  std::vector<std::uint8_t> data;   // CDR with the 4-byte encapsulation header
};

/// Not thread-safe: the recorder's receive thread calls it.
class SceneDeriver {
 public:
  explicit SceneDeriver(const SceneOptions& options = {});
  ~SceneDeriver();
  SceneDeriver(const SceneDeriver&) = delete;
  SceneDeriver& operator=(const SceneDeriver&) = delete;

  /// Appends to `out` the messages derived from one recorded sample of `topic_key`: none for a topic that
  /// derives nothing, a sample the decimation skips, or one that does not decode (counted).
  void on_sample(const std::string& topic_key, const std::uint8_t* data, std::size_t size,
                 std::vector<DerivedMessage>* out);
  /// Samples of a source topic that did not decode (or held an invalid trajectory).
  std::uint64_t undecodable() const { return undecodable_; }

 private:
  struct State;
  SceneOptions options_;
  std::unique_ptr<State> state_;
  std::uint64_t undecodable_ = 0;
};
}  // namespace mavstack::recorder
