#include "mavstack/recorder/flight_scene.hpp"

#include <cmath>
#include <stdexcept>

namespace mavstack::recorder::scene {
namespace {
foxglove::Pose pose_at(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  foxglove::Pose out;
  out.position = {p.x(), p.y(), p.z()};
  out.orientation = {q.x(), q.y(), q.z(), q.w()};
  return out;
}
Eigen::Quaterniond yaw_rotation(double yaw) { return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())); }

constexpr foxglove::Color kTrajectoryColor{0.16, 0.55, 1.0, 1.0};   // blue
constexpr foxglove::Color kWaypointColor{1.0, 0.75, 0.1, 1.0};      // amber
constexpr foxglove::Color kReferenceColor{0.1, 0.85, 0.3, 1.0};     // green
constexpr foxglove::Color kTruthColor{0.9, 0.2, 0.2, 1.0};          // red
constexpr foxglove::Color kEstimateColor{0.6, 0.3, 0.9, 0.45};      // translucent violet
}  // namespace

StampDecimator::StampDecimator(std::uint64_t period_ns) : period_ns_(period_ns) {
  if (period_ns == 0) throw std::invalid_argument("StampDecimator: period must be > 0");
}

bool StampDecimator::take(std::uint64_t stamp_ns) {
  const std::uint64_t window = stamp_ns / period_ns_;
  if (any_ && window <= last_window_) return false;
  any_ = true;
  last_window_ = window;
  return true;
}

foxglove::FrameTransform frame_transform(std::uint64_t stamp_ns, const std::string& parent, const std::string& child,
                                         const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  foxglove::FrameTransform t;
  t.timestamp = foxglove::to_time(stamp_ns);
  t.parent_frame_id = parent;
  t.child_frame_id = child;
  t.translation = {p.x(), p.y(), p.z()};
  t.rotation = {q.x(), q.y(), q.z(), q.w()};
  return t;
}

std::vector<double> sample_times(double duration_s, double step_s) {
  if (!(step_s > 0.0) || !std::isfinite(step_s)) throw std::invalid_argument("sample_times: step must be > 0");
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) throw std::invalid_argument("sample_times: bad duration");
  std::vector<double> t;
  const auto n = static_cast<std::size_t>(std::floor(duration_s / step_s));
  t.reserve(n + 2);
  for (std::size_t i = 0; i <= n; ++i) t.push_back(static_cast<double>(i) * step_s);
  // The end itself, unless the grid already ends there (within rounding).
  if (duration_s - t.back() > 1e-9 * std::max(1.0, duration_s)) t.push_back(duration_s);
  return t;
}

foxglove::SceneUpdate trajectory_scene(std::uint64_t stamp_ns, const trajectory::PiecewisePolynomial& polynomial,
                                       std::uint64_t start_time_ns, std::uint64_t trajectory_id, double step_s) {
  foxglove::SceneEntity e;
  e.timestamp = foxglove::to_time(stamp_ns);
  e.frame_id = kWorldFrame;
  e.id = "trajectory";
  e.metadata = {{"trajectory_id", std::to_string(trajectory_id)},
                {"start_s", std::to_string(static_cast<double>(start_time_ns) * 1e-9)},
                {"duration_s", std::to_string(polynomial.duration())}};
  foxglove::LinePrimitive line;
  line.type = foxglove::LineType::kLineStrip;
  line.thickness = 0.02;
  line.color = kTrajectoryColor;
  for (double t : sample_times(polynomial.duration(), step_s)) {
    const Eigen::Vector3d p = polynomial.sample(t).p_W;
    line.points.push_back({p.x(), p.y(), p.z()});
  }
  e.lines.push_back(std::move(line));
  double joint = 0.0;
  const auto waypoint = [&](double t) {
    foxglove::SpherePrimitive s;
    s.pose = pose_at(polynomial.sample(t).p_W, Eigen::Quaterniond::Identity());
    s.size = {0.08, 0.08, 0.08};
    s.color = kWaypointColor;
    e.spheres.push_back(s);
  };
  if (!polynomial.empty()) waypoint(0.0);
  for (const auto& segment : polynomial.segments()) {
    joint += segment.duration_s;
    waypoint(std::min(joint, polynomial.duration()));
  }
  foxglove::SceneUpdate u;
  u.entities.push_back(std::move(e));
  return u;
}

foxglove::PosesInFrame trajectory_poses(std::uint64_t stamp_ns, const trajectory::PiecewisePolynomial& polynomial,
                                        double step_s) {
  foxglove::PosesInFrame out;
  out.timestamp = foxglove::to_time(stamp_ns);
  out.frame_id = kWorldFrame;
  for (double t : sample_times(polynomial.duration(), step_s)) {
    const trajectory::FlatState s = polynomial.sample(t);
    out.poses.push_back(pose_at(s.p_W, yaw_rotation(s.yaw)));
  }
  return out;
}

foxglove::SceneUpdate reference_scene(std::uint64_t stamp_ns, const Eigen::Vector3d& p_ref_W, double yaw_ref) {
  foxglove::SceneEntity e;
  e.timestamp = foxglove::to_time(stamp_ns);
  e.frame_id = kWorldFrame;
  e.id = "reference";
  foxglove::SpherePrimitive s;
  s.pose = pose_at(p_ref_W, Eigen::Quaterniond::Identity());
  s.size = {0.06, 0.06, 0.06};
  s.color = kReferenceColor;
  e.spheres.push_back(s);
  foxglove::ArrowPrimitive a;
  a.pose = pose_at(p_ref_W, yaw_rotation(yaw_ref));
  a.shaft_length = 0.15;
  a.shaft_diameter = 0.015;
  a.head_length = 0.05;
  a.head_diameter = 0.04;
  a.color = kReferenceColor;
  e.arrows.push_back(a);
  foxglove::SceneUpdate u;
  u.entities.push_back(std::move(e));
  return u;
}

foxglove::ErrorVector error_vector(std::uint64_t stamp_ns, const Eigen::Vector3d& value, const Eigen::Vector3d& reference,
                                   const Eigen::Vector3d& bound) {
  foxglove::ErrorVector e;
  e.stamp_ns = stamp_ns;
  const Eigen::Vector3d d = value - reference;
  for (int i = 0; i < 3; ++i) {
    e.error_W[i] = d[i];
    e.bound_W[i] = bound[i];
  }
  e.norm_m = d.norm();
  return e;
}

foxglove::SceneUpdate vehicle_scene(std::uint64_t stamp_ns, double arm_length) {
  foxglove::SceneUpdate u;
  for (const auto& [frame, color] : {std::pair{kTruthFrame, kTruthColor}, std::pair{kEstimateFrame, kEstimateColor}}) {
    foxglove::SceneEntity e;
    e.timestamp = foxglove::to_time(stamp_ns);
    e.frame_id = frame;
    e.id = frame;
    e.frame_locked = true;  // follows its frame: one message draws the body for the whole flight
    foxglove::CylinderPrimitive body;
    body.pose = pose_at(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
    body.size = {2.0 * arm_length, 2.0 * arm_length, 0.2 * arm_length};
    body.color = color;
    e.cylinders.push_back(body);
    foxglove::ArrowPrimitive heading;
    heading.pose = pose_at(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
    heading.shaft_length = 1.5 * arm_length;
    heading.shaft_diameter = 0.1 * arm_length;
    heading.head_length = 0.5 * arm_length;
    heading.head_diameter = 0.25 * arm_length;
    heading.color = color;
    e.arrows.push_back(heading);
    u.entities.push_back(std::move(e));
  }
  return u;
}
}  // namespace mavstack::recorder::scene
