#include "mavstack/trajectory/piecewise_polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mavstack::trajectory {
namespace {
// falling[d][k] = k!/(k-d)!, the factor of c[k] t^(k-d) in the d-th derivative; degrees up to 15.
constexpr int kMaxCoefficients = 16;
struct FallingTable {
  double f[5][kMaxCoefficients];
  constexpr FallingTable() : f() {
    for (int d = 0; d < 5; ++d) {
      for (int k = 0; k < kMaxCoefficients; ++k) {
        double v = k >= d ? 1.0 : 0.0;
        for (int i = 0; i < d && k >= d; ++i) v *= static_cast<double>(k - i);
        f[d][k] = v;
      }
    }
  }
};
constexpr FallingTable kFalling{};

// Horner on each derivative; `stride` steps between coefficients (rows of a column-major matrix).
inline void evaluate_strided(const double* c, int count, int stride, double t, double* out, int derivatives) {
  for (int d = 0; d < derivatives; ++d) {
    double acc = 0.0;
    for (int k = count - 1; k >= d; --k) {
      const double falling = k < kMaxCoefficients ? kFalling.f[d][k] : [&] {
        double v = 1.0;
        for (int i = 0; i < d; ++i) v *= static_cast<double>(k - i);
        return v;
      }();
      acc = acc * t + falling * c[static_cast<std::ptrdiff_t>(k) * stride];
    }
    out[d] = acc;
  }
}
}  // namespace

void evaluate_derivatives(const double* c, int count, double t, double* out, int derivatives) {
  evaluate_strided(c, count, 1, t, out, derivatives);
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
    // Column-major storage: a row's coefficients are 4 apart; no copy on the 1 kHz path.
    evaluate_strided(c.data() + axis, count, static_cast<int>(c.outerStride()), tau, d, 5);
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
