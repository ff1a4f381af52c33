#include "mavstack/allocation/allocator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "bounded_lp.hpp"

namespace mavstack::allocation {
namespace {

using detail::LpMatrix;
using detail::LpVector;

constexpr int kRoll = 0;
constexpr int kPitch = 1;
constexpr int kYaw = 2;
constexpr int kThrust = 3;
constexpr unsigned row_bit(int row) { return 1U << row; }
constexpr unsigned kAllRows = 0xF;

// In normalized units (x = n^2 / n_max^2): how far outside the limits still counts as inside,
// how much a request may move before it counts as modified, and how far an attainable range
// must reach past its hover value.
constexpr double kBoxTolerance = 1e-12;
constexpr double kModifiedTolerance = 1e-7;
constexpr double kAttainableMargin = 1e-6;

// Priority weights of the last-resort stage: thrust >> roll, pitch >> yaw.
constexpr double kLastResortWeights[4] = {1e3, 1e3, 1.0, 1e6};

bool differs(double a, double b) { return std::abs(a - b) > kModifiedTolerance * (1.0 + std::abs(b)); }

// A normalized request beyond this is unattainable by orders of magnitude (|A x| <= 8 for x in [0, 1]).
constexpr double kMaxNormalizedRequest = 1e6;

// v = diag(k)^-1 u_i / n_max^2 bounded by kMaxNormalizedRequest as degrade() would treat it: yaw and thrust
// clamped, roll and pitch scaled together (direction kept). A finite u_i near DBL_MAX otherwise overflows
// to an infinite v, and the LPs to NaN speeds (found by fuzz_allocator: roll -4.9e304 rad/s^2).
Eigen::Vector4d normalized_request(const Eigen::Vector4d& u_i, const Eigen::Vector4d& k, double scale) {
  Eigen::Vector4d v = u_i.cwiseQuotient(k) / scale;
  if ((v.array().abs() <= kMaxNormalizedRequest).all()) return v;  // every request that can matter
  for (const int row : {kYaw, kThrust}) v(row) = std::clamp(v(row), -kMaxNormalizedRequest, kMaxNormalizedRequest);
  const double m = std::max(std::abs(u_i(kRoll)), std::abs(u_i(kPitch)));
  if (m > 0.0) {
    // The direction from u_i / m (components in [-1, 1]), which cannot overflow.
    const Eigen::Vector2d direction(u_i(kRoll) / m / k(kRoll) / scale, u_i(kPitch) / m / k(kPitch) / scale);
    const double length = direction.norm();
    if (m > kMaxNormalizedRequest / length) {
      v(kRoll) = direction(0) / length * kMaxNormalizedRequest;
      v(kPitch) = direction(1) / length * kMaxNormalizedRequest;
    }
  }
  return v;
}

}  // namespace

Allocator::Allocator(const Geometry& geometry, const AllocatorParameters& parameters)
    : parameters_(parameters) {
  const Eigen::Matrix<double, 4, Eigen::Dynamic> a = geometry.allocation_matrix();
  if (a.cols() < 1 || a.cols() > kMaxRotors || !a.allFinite()) {
    throw std::invalid_argument("geometry '" + std::string(geometry.name()) + "': needs 1 to " +
                                std::to_string(kMaxRotors) + " rotors and a finite A");
  }
  const AllocatorParameters& p = parameters;
  if (!p.k.allFinite() || (p.k.array() <= 0.0).any()) {
    throw std::invalid_argument("allocator: every k of Eq. 18 must be finite and > 0");
  }
  if (!(p.rotor_speed_min_rad_s >= 0.0) || !(p.rotor_speed_max_rad_s > p.rotor_speed_min_rad_s) ||
      !std::isfinite(p.rotor_speed_max_rad_s)) {
    throw std::invalid_argument("allocator: need 0 <= n_min < n_max");
  }
  if (!(p.hover_thrust_m_s2 > 0.0) || !std::isfinite(p.hover_thrust_m_s2)) {
    throw std::invalid_argument("allocator: hover thrust must be finite and > 0");
  }
  a_ = a;
  scale_ = p.rotor_speed_max_rad_s * p.rotor_speed_max_rad_s;
  x_min_ = p.rotor_speed_min_rad_s * p.rotor_speed_min_rad_s / scale_;
  set_failed_rotors(std::vector<bool>(static_cast<std::size_t>(a_.cols()), false));
}

void Allocator::set_failed_rotors(const std::vector<bool>& failed) {
  if (static_cast<int>(failed.size()) != rotor_count()) {
    throw std::invalid_argument("set_failed_rotors: expected " + std::to_string(rotor_count()) +
                                " flags, got " + std::to_string(failed.size()));
  }
  failed_ = failed;
  active_count_ = 0;
  for (int i = 0; i < rotor_count(); ++i) {
    if (!failed_[static_cast<std::size_t>(i)]) {
      active_[static_cast<std::size_t>(active_count_++)] = i;
    }
  }
  a_active_.resize(4, active_count_);
  for (int j = 0; j < active_count_; ++j) {
    a_active_.col(j) = a_.col(active_[static_cast<std::size_t>(j)]);
  }
  // Eq. (17): A^+ once per failure set. SVD with the usual rank threshold, so a failure set that
  // loses an axis (rank < 4) still gets the minimum-norm least-squares inverse.
  pinv_.setZero(rotor_count(), 4);
  pinv_active_.setZero(active_count_, 4);
  if (active_count_ > 0) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(a_active_),
                                                Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd sigma = svd.singularValues();
    const double threshold =
        std::max(4, active_count_) * std::numeric_limits<double>::epsilon() * sigma(0);
    Eigen::VectorXd sigma_inverse = Eigen::VectorXd::Zero(sigma.size());
    for (Eigen::Index i = 0; i < sigma.size(); ++i) {
      if (sigma(i) > threshold) {
        sigma_inverse(i) = 1.0 / sigma(i);
      }
    }
    pinv_active_ = svd.matrixV() * sigma_inverse.asDiagonal() * svd.matrixU().transpose();
    for (int j = 0; j < active_count_; ++j) {
      pinv_.row(active_[static_cast<std::size_t>(j)]) = pinv_active_.row(j);
    }
  }
  analyse_attainability();
}

Eigen::Vector4d Allocator::request_from(const RotorVector& n_squared) const {
  return parameters_.k.cwiseProduct(a_ * n_squared);  // Eq. (18)
}

// A point of the box with the selected rows of A x equal to v.
bool Allocator::find_point(unsigned rows, const Eigen::Vector4d& v, Active* x) const {
  const int n = active_count_;
  const int m = __builtin_popcount(rows);
  LpMatrix e(m, n);
  LpVector b(m);
  int r = 0;
  for (int row = 0; row < 4; ++row) {
    if ((rows & row_bit(row)) != 0U) {
      e.row(r) = a_active_.row(row);
      b(r++) = v(row);
    }
  }
  LpVector solution;
  if (!detail::solve_bounded_lp(e, b, LpVector::Zero(n), LpVector::Constant(n, x_min_),
                                LpVector::Ones(n), &solution)) {
    return false;
  }
  *x = solution;
  return true;
}

// Range of row `row` of A x over the box with the `fixed_rows` of A x equal to v.
bool Allocator::row_range(int row, unsigned fixed_rows, const Eigen::Vector4d& v, double* lo,
                          double* hi) const {
  const int n = active_count_;
  const int m = __builtin_popcount(fixed_rows);
  LpMatrix e(m, n);
  LpVector b(m);
  int r = 0;
  for (int fixed = 0; fixed < 4; ++fixed) {
    if ((fixed_rows & row_bit(fixed)) != 0U) {
      e.row(r) = a_active_.row(fixed);
      b(r++) = v(fixed);
    }
  }
  const LpVector objective = a_active_.row(row).transpose();
  const LpVector x_lo = LpVector::Constant(n, x_min_);
  const LpVector x_hi = LpVector::Ones(n);
  LpVector x_min;
  LpVector x_max;
  if (!detail::solve_bounded_lp(e, b, objective, x_lo, x_hi, &x_min) ||
      !detail::solve_bounded_lp(e, b, -objective, x_lo, x_hi, &x_max)) {
    return false;
  }
  *lo = objective.dot(x_min);
  *hi = objective.dot(x_max);
  return true;
}

// Largest s in [0, 1] with roll, pitch = s * v and thrust = v(3) attainable (yaw free).
bool Allocator::max_roll_pitch_scale(const Eigen::Vector4d& v, double* scale) const {
  const int n = active_count_;
  LpMatrix e = LpMatrix::Zero(3, n + 1);  // variables [x; s]
  e.row(0).head(n) = a_active_.row(kRoll);
  e(0, n) = -v(kRoll);
  e.row(1).head(n) = a_active_.row(kPitch);
  e(1, n) = -v(kPitch);
  e.row(2).head(n) = a_active_.row(kThrust);
  LpVector b = LpVector::Zero(3);
  b(2) = v(kThrust);
  LpVector c = LpVector::Zero(n + 1);
  c(n) = -1.0;
  LpVector lo = LpVector::Constant(n + 1, x_min_);
  LpVector hi = LpVector::Ones(n + 1);
  lo(n) = 0.0;
  LpVector solution;
  if (!detail::solve_bounded_lp(e, b, c, lo, hi, &solution)) {
    return false;
  }
  *scale = solution(n);
  return true;
}

// Last resort, when not even roll = pitch = 0 is attainable at any thrust (e.g. a quadrotor that
// lost a rotor): the weighted L1-closest attainable request, weights in priority order.
Allocator::Active Allocator::closest_deviation(const Eigen::Vector4d& v) const {
  const int n = active_count_;
  LpMatrix e = LpMatrix::Zero(4, n + 8);  // variables [x; e_plus (4); e_minus (4)]
  e.leftCols(n) = a_active_;
  e.middleCols(n, 4) = -Eigen::Matrix4d::Identity();
  e.rightCols(4) = Eigen::Matrix4d::Identity();
  LpVector c = LpVector::Zero(n + 8);
  LpVector lo = LpVector::Zero(n + 8);
  LpVector hi = LpVector::Constant(n + 8, v.cwiseAbs().maxCoeff() + kMaxRotors + 1.0);
  lo.head(n).setConstant(x_min_);
  hi.head(n).setOnes();
  for (int i = 0; i < 4; ++i) {
    c(n + i) = c(n + 4 + i) = kLastResortWeights[i];
  }
  LpVector solution;
  // Always feasible (the deviations absorb any request); the fallback only guards the pivot limit.
  if (!detail::solve_bounded_lp(e, LpVector(v), c, lo, hi, &solution)) {
    return Active::Constant(n, x_min_);
  }
  return solution.head(n);
}

// The request actually flown when v itself is out of reach, in priority order.
Allocator::Active Allocator::degrade(const Eigen::Vector4d& v, unsigned* modified) const {
  Eigen::Vector4d target = v;
  const unsigned roll_pitch_thrust = row_bit(kRoll) | row_bit(kPitch) | row_bit(kThrust);
  // Yaw moves to the nearest value attainable with the other three as they are now.
  auto clamp_yaw = [&]() {
    double lo = 0.0;
    double hi = 0.0;
    if (!row_range(kYaw, roll_pitch_thrust, target, &lo, &hi)) {
      return false;
    }
    const double yaw = std::clamp(target(kYaw), lo, hi);
    if (differs(yaw, target(kYaw))) {
      *modified |= kModifiedYaw;
    }
    target(kYaw) = yaw;
    return true;
  };
  auto scale_roll_pitch = [&]() {
    double s = 1.0;
    if (!max_roll_pitch_scale(target, &s)) {
      return false;
    }
    if (differs(s * target(kRoll), target(kRoll)) || differs(s * target(kPitch), target(kPitch))) {
      *modified |= kModifiedRollPitch;
    }
    target.head<2>() *= s;
    return true;
  };

  bool reached = clamp_yaw();
  if (!reached && scale_roll_pitch()) {
    reached = clamp_yaw();
  }
  if (!reached) {
    double lo = 0.0;
    double hi = 0.0;
    Eigen::Vector4d level = target;
    level.head<2>().setZero();
    if (row_range(kThrust, row_bit(kRoll) | row_bit(kPitch), level, &lo, &hi)) {
      const double thrust = std::clamp(target(kThrust), lo, hi);
      if (differs(thrust, target(kThrust))) {
        *modified |= kModifiedThrust;
      }
      target(kThrust) = thrust;
      reached = scale_roll_pitch() && clamp_yaw();
    }
  }
  Active x;
  if (reached && find_point(kAllRows, target, &x)) {
    return minimum_norm_within_limits(x, target);
  }
  x = closest_deviation(v);
  const Eigen::Vector4d flown = a_active_ * x;
  if (differs(flown(kYaw), v(kYaw))) *modified |= kModifiedYaw;
  if (differs(flown(kRoll), v(kRoll)) || differs(flown(kPitch), v(kPitch))) *modified |= kModifiedRollPitch;
  if (differs(flown(kThrust), v(kThrust))) *modified |= kModifiedThrust;
  return x;
}

// The minimum-norm x within the limits with A x = v: min |x|^2 s.t. A x = v, x_min <= x <= 1,
// by a primal active-set method on the bounds, started from a feasible point (so every iterate
// meets A x = v). With all bounds inactive this is A^+ v of Eq. (17), so the result only departs
// from the paper's least-energy solution where the limits force it.
Allocator::Active Allocator::minimum_norm_within_limits(const Active& feasible,
                                                 const Eigen::Vector4d& v) const {
  const int n = active_count_;
  Active x = feasible;
  Eigen::Array<int, Eigen::Dynamic, 1, 0, kMaxRotors, 1> bound =
      Eigen::Array<int, Eigen::Dynamic, 1, 0, kMaxRotors, 1>::Zero(n);  // -1 at x_min, +1 at 1
  const auto gram_pinv = [&](Eigen::Matrix4d* pinv) {
    Eigen::Matrix4d gram = Eigen::Matrix4d::Zero();
    for (int i = 0; i < n; ++i) {
      if (bound(i) == 0) gram += a_active_.col(i) * a_active_.col(i).transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(gram);
    const double threshold = 1e-10 * std::max(1.0, eigen.eigenvalues().cwiseAbs().maxCoeff());
    Eigen::Vector4d inverse = Eigen::Vector4d::Zero();
    for (int i = 0; i < 4; ++i) {
      if (eigen.eigenvalues()(i) > threshold) inverse(i) = 1.0 / eigen.eigenvalues()(i);
    }
    *pinv = eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
  };
  for (int iteration = 0; iteration < 4 * kMaxRotors; ++iteration) {
    // Minimum-norm free part for the bounds held: x_F = A_F^T (A_F A_F^T)^+ (v - A_W x_W).
    Eigen::Matrix4d pinv;
    gram_pinv(&pinv);
    Eigen::Vector4d rest = v;
    for (int i = 0; i < n; ++i) {
      if (bound(i) != 0) rest -= a_active_.col(i) * x(i);
    }
    const Eigen::Vector4d y = pinv * rest;
    Active target = x;
    for (int i = 0; i < n; ++i) {
      if (bound(i) == 0) target(i) = a_active_.col(i).dot(y);
    }
    double step = 1.0;
    int blocking = -1;
    for (int i = 0; i < n; ++i) {
      const double d = target(i) - x(i);
      if (bound(i) != 0 || std::abs(d) < 1e-15) continue;
      const double limit = d > 0.0 ? 1.0 : x_min_;
      const double s = (limit - x(i)) / d;
      if (s < step) {
        step = std::max(s, 0.0);
        blocking = i;
      }
    }
    x += step * (target - x);
    if (blocking >= 0) {
      bound(blocking) = target(blocking) > x(blocking) ? 1 : -1;
      x(blocking) = bound(blocking) > 0 ? 1.0 : x_min_;
      continue;
    }
    // KKT: x_i + a_i . lambda = 0 on free rotors; a held bound stays only if its multiplier
    // pushes outward (at x_min: x_i + a_i . lambda >= 0; at 1: <= 0).
    const Eigen::Vector4d lambda = -y;  // from x_F = A_F^T y
    int release = -1;
    double worst = -1e-12;
    for (int i = 0; i < n; ++i) {
      if (bound(i) == 0) continue;
      const double g = (x(i) + a_active_.col(i).dot(lambda)) * (bound(i) < 0 ? 1.0 : -1.0);
      if (g < worst) {
        worst = g;
        release = i;
      }
    }
    if (release < 0) break;
    bound(release) = 0;
  }
  // Removes rounding from A x = v (a minimal correction, then back into the limits).
  x = x.cwiseMax(x_min_).cwiseMin(1.0);
  x = (x + pinv_active_ * (v - a_active_ * x)).cwiseMax(x_min_).cwiseMin(1.0);
  return x;
}

AllocationResult Allocator::allocate(const Eigen::Vector4d& u_i) const {
  AllocationResult result;
  result.attainable_axes = attainable_.axes;
  RotorVector n_squared = RotorVector::Zero(rotor_count());
  Active x = Active::Constant(active_count_, x_min_);
  if (!u_i.allFinite()) {
    result.saturated = true;
    result.modified = kModifiedYaw | kModifiedRollPitch | kModifiedThrust;
  } else if (active_count_ > 0) {
    const Eigen::Vector4d v = normalized_request(u_i, parameters_.k, scale_);
    x = pinv_active_ * v;  // Eq. (17)
    // With a failure set of rank < 4, A^+ v is only the least-squares fit: check it is exact.
    const bool exact = (a_active_ * x - v).cwiseAbs().maxCoeff() <= detail::kLpTolerance;
    const bool inside =
        (x.array() >= x_min_ - kBoxTolerance).all() && (x.array() <= 1.0 + kBoxTolerance).all();
    if (!exact || !inside) {
      Active feasible;
      if (find_point(kAllRows, v, &feasible)) {
        x = minimum_norm_within_limits(feasible, v);
        result.used_null_space = true;
      } else {
        x = degrade(v, &result.modified);
        result.saturated = true;
      }
    }
    x = x.cwiseMax(x_min_).cwiseMin(1.0);  // never a negative n^2, never beyond n_max
  } else {
    result.saturated = u_i.norm() > 0.0;
    result.modified = kModifiedYaw | kModifiedRollPitch | kModifiedThrust;
  }
  for (int j = 0; j < active_count_; ++j) {
    n_squared(active_[static_cast<std::size_t>(j)]) = x(j) * scale_;
  }
  result.rotor_speeds_squared = n_squared;
  result.rotor_speeds_rad_s = n_squared.cwiseSqrt();
  result.achieved = request_from(n_squared);
  return result;
}

void Allocator::analyse_attainability() {
  attainable_ = AttainableAtHover{};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  attainable_.min.setConstant(nan);
  attainable_.max.setConstant(nan);
  if (active_count_ == 0) {
    return;
  }
  Eigen::Vector4d hover = Eigen::Vector4d::Zero();
  hover(kThrust) = parameters_.hover_thrust_m_s2 / parameters_.k(kThrust) / scale_;
  const unsigned fixed[4] = {
      row_bit(kPitch) | row_bit(kThrust),                  // roll: yaw free
      row_bit(kRoll) | row_bit(kThrust),                   // pitch: yaw free
      row_bit(kRoll) | row_bit(kPitch) | row_bit(kThrust), // yaw: everything else held
      row_bit(kRoll) | row_bit(kPitch),                    // thrust: yaw free
  };
  for (int row = 0; row < 4; ++row) {
    double lo = 0.0;
    double hi = 0.0;
    if (!row_range(row, fixed[row], hover, &lo, &hi)) {
      continue;
    }
    const double to_u = parameters_.k(row) * scale_;
    attainable_.min(row) = lo * to_u;
    attainable_.max(row) = hi * to_u;
    if (lo < hover(row) - kAttainableMargin && hi > hover(row) + kAttainableMargin) {
      attainable_.axes |= row_bit(row);
    }
  }
}

}  // namespace mavstack::allocation
