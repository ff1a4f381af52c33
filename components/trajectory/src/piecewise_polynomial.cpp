#include "mavstack/trajectory/piecewise_polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mavstack::trajectory {
void evaluate_derivatives(const double* c, int count, double t, double* out, int derivatives) {
  for (int d = 0; d < derivatives; ++d) {
    // Horner on the d-th derivative: coefficient k contributes k!/(k-d)! c[k] t^(k-d).
    double acc = 0.0;
    for (int k = count - 1; k >= d; --k) {
      double falling = 1.0;
      for (int i = 0; i < d; ++i) falling *= static_cast<double>(k - i);
      acc = acc * t + falling * c[k];
    }
    out[d] = acc;
  }
}

PiecewisePolynomial::PiecewisePolynomial(std::vector<Segment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) throw std::invalid_argument("trajectory has no segments");
  const Eigen::Index cols = segments_[0].coefficients.cols();
  if (cols < 1) throw std::invalid_argument("segment 0 has no coefficients");
  double t = 0.0;
  for (std::size_t m = 0; m < segments_.size(); ++m) {
    const Segment& s = segments_[m];
    if (!(std::isfinite(s.duration_s) && s.duration_s > 0.0)) {
      throw std::invalid_argument("segment " + std::to_string(m) + ": duration must be finite and > 0");
    }
    if (s.coefficients.cols() != cols) throw std::invalid_argument("segment " + std::to_string(m) + ": degree differs");
    if (!s.coefficients.allFinite()) throw std::invalid_argument("segment " + std::to_string(m) + ": non-finite coefficient");
    start_times_.push_back(t);
    t += s.duration_s;
  }
}

std::size_t PiecewisePolynomial::locate(double t) const {
  const std::size_t n = segments_.size();
  std::size_t i = std::min(hint_, n - 1);
  const auto inside = [&](std::size_t k) {
    return t >= start_times_[k] && (k + 1 == n || t < start_times_[k + 1]);
  };
  if (!inside(i)) {
    if (i + 1 < n && inside(i + 1)) {
      ++i;
    } else {
      const auto it = std::upper_bound(start_times_.begin(), start_times_.end(), t);
      i = it == start_times_.begin() ? 0 : static_cast<std::size_t>(it - start_times_.begin()) - 1;
    }
  }
  hint_ = i;
  return i;
}

FlatState PiecewisePolynomial::sample(double t) const {
  FlatState s;
  if (segments_.empty()) return s;
  bool at_rest = false;
  std::size_t m = 0;
  double tau = 0.0;
  if (t <= 0.0) {
    at_rest = t < 0.0;
  } else if (t >= duration()) {
    m = segments_.size() - 1;
    tau = segments_[m].duration_s;
    at_rest = true;
  } else {
    m = locate(t);
    tau = t - start_times_[m];
  }
  const auto& c = segments_[m].coefficients;
  const int count = static_cast<int>(c.cols());
  double d[5];
  for (int axis = 0; axis < 4; ++axis) {
    Eigen::Matrix<double, 1, Eigen::Dynamic> row = c.row(axis);
    evaluate_derivatives(row.data(), count, tau, d, 5);
    if (at_rest) std::fill(d + 1, d + 5, 0.0);
    if (axis < 3) {
      s.p_W[axis] = d[0];
      s.v_W[axis] = d[1];
      s.a_W[axis] = d[2];
      s.j_W[axis] = d[3];
      s.s_W[axis] = d[4];
    } else {
      s.yaw = d[0];
      s.yaw_rate = d[1];
      s.yaw_accel = d[2];
    }
  }
  return s;
}
}  // namespace mavstack::trajectory
