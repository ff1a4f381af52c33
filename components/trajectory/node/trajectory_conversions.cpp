#include "trajectory_conversions.hpp"

#include <stdexcept>

namespace mavstack::trajectory {
namespace {
std::array<double, 13>& row_of(msg::TrajectorySegment& s, int axis) {
  switch (axis) {
    case 0: return s.coeff_x();
    case 1: return s.coeff_y();
    case 2: return s.coeff_z();
    default: return s.coeff_yaw();
  }
}
const std::array<double, 13>& row_of(const msg::TrajectorySegment& s, int axis) {
  return row_of(const_cast<msg::TrajectorySegment&>(s), axis);
}
}  // namespace

StampedTrajectory to_core(const msg::Trajectory& message) {
  if (message.degree() > kMaxMessageCoefficients - 1) {
    throw std::invalid_argument("trajectory degree " + std::to_string(message.degree()) + " exceeds 12");
  }
  const int count = message.degree() + 1;
  std::vector<Segment> segments;
  segments.reserve(message.segments().size());
  for (const msg::TrajectorySegment& s : message.segments()) {
    Segment seg;
    seg.duration_s = s.duration_s();
    seg.coefficients.resize(4, count);
    for (int axis = 0; axis < 4; ++axis) {
      for (int k = 0; k < count; ++k) seg.coefficients(axis, k) = row_of(s, axis)[static_cast<std::size_t>(k)];
    }
    segments.push_back(std::move(seg));
  }
  StampedTrajectory t;
  t.polynomial = PiecewisePolynomial(std::move(segments));  // validates durations and coefficients
  t.start_time_ns = message.start_time_ns();
  t.trajectory_id = message.trajectory_id();
  t.request_id = message.request_id();
  return t;
}

msg::Trajectory to_msg(const StampedTrajectory& trajectory, std::uint64_t stamp_ns) {
  const PiecewisePolynomial& p = trajectory.polynomial;
  if (p.degree() > kMaxMessageCoefficients - 1) {
    throw std::invalid_argument("trajectory degree " + std::to_string(p.degree()) + " exceeds the message's 12");
  }
  if (p.segment_count() > kMaxMessageSegments) {
    throw std::invalid_argument(std::to_string(p.segment_count()) + " segments exceed the message's 256");
  }
  msg::Trajectory m;
  m.header().stamp_ns(stamp_ns);
  m.header().sample_stamp_ns(stamp_ns);
  m.trajectory_id(trajectory.trajectory_id);
  m.request_id(trajectory.request_id);
  m.start_time_ns(trajectory.start_time_ns);
  m.degree(static_cast<std::uint16_t>(p.degree()));
  for (const Segment& seg : p.segments()) {
    msg::TrajectorySegment s;
    s.duration_s(seg.duration_s);
    for (int axis = 0; axis < 4; ++axis) {
      auto& row = row_of(s, axis);
      row.fill(0.0);
      for (Eigen::Index k = 0; k < seg.coefficients.cols(); ++k) row[static_cast<std::size_t>(k)] = seg.coefficients(axis, k);
    }
    m.segments().push_back(s);
  }
  return m;
}
}  // namespace mavstack::trajectory
