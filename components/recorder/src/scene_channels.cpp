#include "mavstack/recorder/scene_channels.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

#include "mavstack/common/eigen_arrays.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/trajectory.h"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/flight_scene.hpp"
#include "trajectory_conversions.hpp"

namespace mavstack::recorder {
namespace {
enum Channel : std::size_t {
  kTfTruth, kTfEstimate, kReference, kTrajectory, kTrajectoryPoses, kVehicle, kTrackingError, kEstimatorError
};
constexpr std::uint64_t kPairWindowNs = 2'000'000'000;  // samples kept for pairing: 2 s of stamps

// Every message starts with its StampHeader: stamp_ns is the first 8 bytes after the encapsulation
// header. Reading it first lets the decimation skip 49 of 50 samples without decoding them.
bool peek_stamp(const std::uint8_t* data, std::size_t size, std::uint64_t* stamp_ns) {
  if (size < 12 || data[1] != 0x01) return false;  // CDR_LE only, as Fast DDS writes on x86-64/aarch64
  std::memcpy(stamp_ns, data + 4, 8);
  return true;
}

template <class T>
bool decode(const std::uint8_t* data, std::size_t size, T* sample) {
  return msg::deserialize_cdr(msg::type_entry<T>(), data, size, sample);
}
}  // namespace

const std::vector<SceneChannel>& scene_channels() {
  static const std::vector<SceneChannel> channels = {
      {"mavstack/scene/tf/truth", "FrameTransform", "ground_truth", ""},
      {"mavstack/scene/tf/estimate", "FrameTransform", "vehicle_state", ""},
      {"mavstack/scene/reference", "SceneUpdate", "controller_reference", ""},
      {"mavstack/scene/trajectory", "SceneUpdate", "trajectory", ""},
      {"mavstack/scene/trajectory_poses", "PosesInFrame", "trajectory", ""},
      {"mavstack/scene/vehicle", "SceneUpdate", "ground_truth", ""},
      {"mavstack/scene/tracking_error", "ErrorVector", "ground_truth", "controller_reference"},
      {"mavstack/scene/estimator_error", "ErrorVector", "vehicle_state", "ground_truth"},
  };
  return channels;
}

struct SceneDeriver::State {
  explicit State(std::uint64_t period_ns) : truth(period_ns), estimate(period_ns), reference(period_ns) {}
  scene::StampDecimator truth, estimate, reference;
  bool vehicle_sent = false;
  msg::GroundTruth ground_truth;
  msg::VehicleState vehicle_state;
  msg::ControllerReference controller_reference;
  msg::Trajectory trajectory;
  // Decimated samples by stamp, waiting for the other topic's sample of the same stamp.
  std::map<std::uint64_t, Eigen::Vector3d> truth_p, reference_p;
  std::map<std::uint64_t, std::pair<Eigen::Vector3d, Eigen::Vector3d>> estimate_p;  // p_W, 3 sigma
  std::uint64_t newest = 0;

  void prune() {
    const std::uint64_t keep = newest > kPairWindowNs ? newest - kPairWindowNs : 0;
    truth_p.erase(truth_p.begin(), truth_p.lower_bound(keep));
    reference_p.erase(reference_p.begin(), reference_p.lower_bound(keep));
    estimate_p.erase(estimate_p.begin(), estimate_p.lower_bound(keep));
  }
  // The error messages a new sample at `stamp` completes.
  void pair(std::uint64_t stamp, std::vector<DerivedMessage>* out) {
    newest = std::max(newest, stamp);
    const auto t = truth_p.find(stamp);
    if (t != truth_p.end()) {
      if (const auto r = reference_p.find(stamp); r != reference_p.end()) {
        out->push_back({kTrackingError, foxglove::serialize(scene::error_vector(stamp, t->second, r->second,
                                                                                 Eigen::Vector3d::Zero()))});
        reference_p.erase(r);
      }
      if (const auto e = estimate_p.find(stamp); e != estimate_p.end()) {
        out->push_back({kEstimatorError, foxglove::serialize(scene::error_vector(stamp, e->second.first, t->second,
                                                                                  e->second.second))});
        estimate_p.erase(e);
      }
    }
    prune();
  }
};

SceneDeriver::SceneDeriver(const SceneOptions& options)
    : options_(options), state_(std::make_unique<State>(options.period_ns)) {}

SceneDeriver::~SceneDeriver() = default;

void SceneDeriver::on_sample(const std::string& topic_key, const std::uint8_t* data, std::size_t size,
                             std::vector<DerivedMessage>* out) {
  State& s = *state_;
  std::uint64_t stamp = 0;
  if (topic_key == "ground_truth") {
    if (!peek_stamp(data, size, &stamp)) return void(++undecodable_);
    if (!s.truth.take(stamp)) return;
    if (!decode(data, size, &s.ground_truth)) return void(++undecodable_);
    const auto& g = s.ground_truth;
    out->push_back({kTfTruth, foxglove::serialize(scene::frame_transform(stamp, scene::kWorldFrame, scene::kTruthFrame,
                                                                         to_eigen(g.p_W()), to_quaternion(g.q_WB())))});
    if (!s.vehicle_sent) {
      s.vehicle_sent = true;
      out->push_back({kVehicle, foxglove::serialize(scene::vehicle_scene(stamp, options_.body_size_m))});
    }
    s.truth_p[stamp] = to_eigen(g.p_W());
    s.pair(stamp, out);
  } else if (topic_key == "vehicle_state") {
    if (!peek_stamp(data, size, &stamp)) return void(++undecodable_);
    if (!s.estimate.take(stamp)) return;
    if (!decode(data, size, &s.vehicle_state)) return void(++undecodable_);
    const auto& v = s.vehicle_state;
    out->push_back({kTfEstimate, foxglove::serialize(scene::frame_transform(stamp, scene::kWorldFrame,
                                                                            scene::kEstimateFrame, to_eigen(v.p_W()),
                                                                            to_quaternion(v.q_WB())))});
    const auto& c = v.covariance_diag();  // error-state variances, p first (m^2)
    s.estimate_p[stamp] = {to_eigen(v.p_W()), Eigen::Vector3d(3.0 * std::sqrt(c[0]), 3.0 * std::sqrt(c[1]),
                                                              3.0 * std::sqrt(c[2]))};
    s.pair(stamp, out);
  } else if (topic_key == "controller_reference") {
    if (!peek_stamp(data, size, &stamp)) return void(++undecodable_);
    if (!s.reference.take(stamp)) return;
    if (!decode(data, size, &s.controller_reference)) return void(++undecodable_);
    const auto& r = s.controller_reference;
    out->push_back({kReference, foxglove::serialize(scene::reference_scene(stamp, to_eigen(r.p_ref_W()), r.yaw_ref()))});
    s.reference_p[stamp] = to_eigen(r.p_ref_W());
    s.pair(stamp, out);
  } else if (topic_key == "trajectory") {
    if (!decode(data, size, &s.trajectory)) return void(++undecodable_);
    try {
      const trajectory::StampedTrajectory t = trajectory::to_core(s.trajectory);
      stamp = s.trajectory.header().stamp_ns();
      out->push_back({kTrajectory, foxglove::serialize(scene::trajectory_scene(
                                       stamp, t.polynomial, t.start_time_ns, t.trajectory_id, options_.line_step_s))});
      out->push_back({kTrajectoryPoses,
                      foxglove::serialize(scene::trajectory_poses(stamp, t.polynomial, options_.pose_step_s))});
    } catch (const std::invalid_argument&) {  // a malformed trajectory: the controller rejects it too
      ++undecodable_;
    }
  }
}
}  // namespace mavstack::recorder
