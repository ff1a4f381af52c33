#pragma once
// The flight as Foxglove's 3-D panel draws it: pure functions from the recorded quantities (poses,
// trajectory polynomials, the controller's reference) to Foxglove messages. No DDS: the recorder decodes
// the samples and calls these (scene_channels.hpp), a test calls them with plain values.
//
// Frames: "world" is W (z up, as Foxglove's 3-D panel assumes), "vehicle" the true body frame B (from
// ground truth), "vehicle_estimate" the estimator's B. Timestamps are the samples' stamps (the plant's
// simulated clock), so two recordings of one lockstep flight derive the same messages.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "mavstack/recorder/foxglove_messages.hpp"
#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::recorder::scene {
inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kTruthFrame = "vehicle";
inline constexpr const char* kEstimateFrame = "vehicle_estimate";

/// Keeps the first sample of each period of the stamps' clock (windows [k P, (k+1) P)), as the estimator
/// decimates vehicle_state: the same samples whatever the arrival order of the others or the load.
class StampDecimator {
 public:
  /// @throws std::invalid_argument if period_ns is 0.
  explicit StampDecimator(std::uint64_t period_ns);
  /// True for the first stamp seen in its window (a later window, or the first call).
  bool take(std::uint64_t stamp_ns);

 private:
  std::uint64_t period_ns_;
  std::uint64_t last_window_{0};
  bool any_{false};
};

/// The transform of frame `child` in `parent`: translation p (parent coordinates), rotation q mapping child
/// to parent coordinates (q_WB for B in W; Foxglove's x, y, z, w order).
foxglove::FrameTransform frame_transform(std::uint64_t stamp_ns, const std::string& parent, const std::string& child,
                                         const Eigen::Vector3d& p, const Eigen::Quaterniond& q);

/// Local times 0, step, 2 step, ... up to `duration_s`, which is always the last one (no duplicate).
/// @throws std::invalid_argument if step_s is not > 0 or duration_s not finite and >= 0.
std::vector<double> sample_times(double duration_s, double step_s);

/// Entity "trajectory" in W: the polynomial's positions sampled every `step_s` of its time as a line strip,
/// a sphere at each waypoint (the segment joints: start, every segment's end). metadata: trajectory_id,
/// start_s (stamps' clock), duration_s. The entity replaces the previous trajectory's (same id).
foxglove::SceneUpdate trajectory_scene(std::uint64_t stamp_ns, const trajectory::PiecewisePolynomial& polynomial,
                                       std::uint64_t start_time_ns, std::uint64_t trajectory_id, double step_s);

/// The polynomial's poses in W every `step_s`: position and yaw (rotation about z_W).
foxglove::PosesInFrame trajectory_poses(std::uint64_t stamp_ns, const trajectory::PiecewisePolynomial& polynomial,
                                        double step_s);

/// Entity "reference" in W: a sphere at the controller's reference position and an arrow along its yaw.
foxglove::SceneUpdate reference_scene(std::uint64_t stamp_ns, const Eigen::Vector3d& p_ref_W, double yaw_ref);

/// value - reference per axis, its norm, and a per-axis bound (0: none).
foxglove::ErrorVector error_vector(std::uint64_t stamp_ns, const Eigen::Vector3d& value, const Eigen::Vector3d& reference,
                                   const Eigen::Vector3d& bound);

/// Entities "vehicle" and "vehicle_estimate", locked to those frames: a flat body and an arrow along x_B
/// (the heading), opaque for the truth, translucent for the estimate. `arm_length` sets their size (m).
foxglove::SceneUpdate vehicle_scene(std::uint64_t stamp_ns, double arm_length);
}  // namespace mavstack::recorder::scene
