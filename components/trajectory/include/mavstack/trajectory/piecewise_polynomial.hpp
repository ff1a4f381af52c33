#pragma once
// A planned trajectory as the controller evaluates it (Sec. IV, Eq. 22): M segments, each a degree-D
// polynomial per axis x, y, z and yaw in its local time t in [0, T_m]. Pure C++/Eigen.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace mavstack::trajectory {
/// Coefficients lowest power first: row 0..3 = x, y, z, yaw (unwrapped, rad); column k multiplies t^k.
struct Segment {
  double duration_s{0.0};
  Eigen::Matrix<double, 4, Eigen::Dynamic> coefficients;
};

/// Position and derivatives 1..4 in W, yaw and its first two derivatives, at one time.
struct FlatState {
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d a_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d j_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d s_W{Eigen::Vector3d::Zero()};  // snap
  double yaw{0.0};
  double yaw_rate{0.0};
  double yaw_accel{0.0};
};

class PiecewisePolynomial {
 public:
  PiecewisePolynomial() = default;
  /// @throws std::invalid_argument for no segments, a non-positive or non-finite duration, non-finite
  /// coefficients or segments of different degrees.
  explicit PiecewisePolynomial(std::vector<Segment> segments);

  bool empty() const { return segments_.empty(); }
  std::size_t segment_count() const { return segments_.size(); }
  int degree() const { return segments_.empty() ? 0 : static_cast<int>(segments_[0].coefficients.cols()) - 1; }
  double duration() const { return segments_.empty() ? 0.0 : start_times_.back() + segments_.back().duration_s; }
  const std::vector<Segment>& segments() const { return segments_; }

  /// State at time t (s) since the start. Before 0 it is the start position at rest, after the end the
  /// final position and yaw at rest: a finished trajectory holds its end point.
  FlatState sample(double t) const;
  /// Index of the segment containing t (clamped); O(1) for monotone queries, O(log M) otherwise.
  /// Not thread-safe: it keeps a search hint, so one thread samples a given object (the core's thread).
  std::size_t locate(double t) const;

 private:
  std::vector<Segment> segments_;
  std::vector<double> start_times_;
  mutable std::size_t hint_{0};
};

/// Value and derivatives 0..N-1 of sum_k c[k] t^k at t, into out[0..N-1].
void evaluate_derivatives(const double* c, int count, double t, double* out, int derivatives);
}  // namespace mavstack::trajectory
