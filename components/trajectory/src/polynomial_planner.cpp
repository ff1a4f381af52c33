#include "mavstack/trajectory/polynomial_planner.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mavstack::trajectory {
namespace {
using LMat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
constexpr int kEnds = 2 * kJointValues;  // e = [g^(0..4)(0), g^(0..4)(1)] of a unit-interval segment
constexpr int kMaxColumns = kAxes;
using JointValues = Eigen::Matrix<double, kJointValues, Eigen::Dynamic, 0, kJointValues, kMaxColumns>;
using Mask = std::array<bool, kJointValues>;

long double falling(int k, int n) {  // k! / (k - n)!
  long double f = 1.0L;
  for (int i = 0; i < n; ++i) f *= static_cast<long double>(k - i);
  return f;
}

// Gaussian elimination with partial pivoting on one fixed-size block, solving A Y = R in place
// (R holds [B_k | r_k] side by side). Fixed sizes let the compiler unroll what Eigen's generic
// triangular solvers would loop over. Returns min|u_ii| / max|u_ii|, 0 for a vanishing pivot.
template <int S, int C>
double eliminate(Eigen::Matrix<double, S, S>* a_in, Eigen::Matrix<double, S, C>* r_in) {
  Eigen::Matrix<double, S, S>& a = *a_in;
  Eigen::Matrix<double, S, C>& r = *r_in;
  double umin = std::numeric_limits<double>::infinity(), umax = 0.0;
  for (int k = 0; k < S; ++k) {
    int p = k;
    for (int i = k + 1; i < S; ++i) {
      if (std::abs(a(i, k)) > std::abs(a(p, k))) p = i;
    }
    if (p != k) {
      a.row(k).swap(a.row(p));
      r.row(k).swap(r.row(p));
    }
    const double pivot = a(k, k);
    umin = std::min(umin, std::abs(pivot));
    umax = std::max(umax, std::abs(pivot));
    if (!(std::abs(pivot) > 0.0)) return 0.0;
    for (int i = k + 1; i < S; ++i) {
      const double f = a(i, k) / pivot;
      for (int j = k + 1; j < S; ++j) a(i, j) -= f * a(k, j);
      r.row(i) -= f * r.row(k);
    }
  }
  for (int k = S - 1; k >= 0; --k) {
    for (int j = k + 1; j < S; ++j) r.row(k) -= a(k, j) * r.row(j);
    r.row(k) /= a(k, k);
  }
  return umin / umax;
}

// Minimizes sum_m e_m^T P_m e_m over the free joint derivatives of one group of axes sharing a fixed
// pattern, subject to W^T e_m = 0 (D < 9). values[k] holds joint k's 5 values per column: fixed ones
// on input, free ones written on output. Returns the smallest pivot ratio min|u_ii| / max|u_ii| of the
// block LU factors (0 if a pivot vanished).
//
// Block k = [multipliers of segment k-1's S - 4 consistency rows; derivatives 1..4 of joint k], padded to
// the fixed size S so that every block operation is a fixed-size Eigen kernel. Fixed derivatives and
// absent multipliers (block 0) become identity rows with their value on the right, which keeps the
// system symmetric; B_k couples block k to block k + 1 (the lower part is B_k^T).
template <int S>
double solve_group(const Eigen::MatrixXd& hessian, const Eigen::MatrixXd& consistency, int order,
                   const std::vector<double>& durations, const std::vector<Mask>& fixed,
                   std::vector<JointValues>* values) {
  constexpr int q = S - 4;
  using Mat = Eigen::Matrix<double, S, S>;
  using Rhs = Eigen::Matrix<double, S, kMaxColumns>;
  using Vec = Eigen::Matrix<double, S, 1>;
  const int joints = static_cast<int>(fixed.size());
  const int cols = static_cast<int>((*values)[0].cols());
  std::vector<Mat> a(static_cast<std::size_t>(joints), Mat::Zero()), b(static_cast<std::size_t>(joints), Mat::Zero());
  std::vector<Rhs> r(static_cast<std::size_t>(joints), Rhs::Zero());
  const Eigen::Matrix<double, kEnds, kEnds> h = hessian;
  Eigen::Matrix<double, q == 0 ? 1 : q, kEnds> w = Eigen::Matrix<double, q == 0 ? 1 : q, kEnds>::Zero();
  if (q > 0) w = consistency;
  const auto slot = [](int i) { return q + i - 1; };  // derivative i = 1..4 of a joint

  // Assembly, segment by segment: e_m = S_m [d_m; d_m+1] with S_m = diag(T^i), so the physical
  // Hessian is T^(1 - 2o) S H S (time scaling of Eq. 23) and the consistency rows W^T S. Positions
  // (always fixed) go to the right-hand side at once.
  for (int m = 0; m + 1 < joints; ++m) {
    const double t = durations[static_cast<std::size_t>(m)];
    Eigen::Matrix<double, kEnds, 1> tp;
    tp(0) = 1.0;
    for (int i = 1; i < kJointValues; ++i) tp(i) = tp(i - 1) * t;
    tp.tail<kJointValues>() = tp.head<kJointValues>();
    const double wt = std::pow(t, 1 - 2 * order);
    const Eigen::Matrix<double, kEnds, kEnds> p = (wt * tp * tp.transpose()).cwiseProduct(h);
    const std::size_t m0 = static_cast<std::size_t>(m), m1 = m0 + 1;
    Eigen::Matrix<double, 1, kMaxColumns> p0 = Eigen::Matrix<double, 1, kMaxColumns>::Zero(), p1 = p0;
    p0.head(cols) = (*values)[m0].row(0);
    p1.head(cols) = (*values)[m1].row(0);
    for (int i = 1; i < kJointValues; ++i) {
      for (int l = 1; l < kJointValues; ++l) {
        a[m0](slot(i), slot(l)) += p(i, l);
        a[m1](slot(i), slot(l)) += p(kJointValues + i, kJointValues + l);
        b[m0](slot(i), slot(l)) += p(i, kJointValues + l);
      }
      r[m0].row(slot(i)) -= p(i, 0) * p0 + p(i, kJointValues) * p1;
      r[m1].row(slot(i)) -= p(kJointValues + i, 0) * p0 + p(kJointValues + i, kJointValues) * p1;
    }
    for (int rr = 0; rr < q; ++rr) {
      for (int l = 1; l < kJointValues; ++l) {
        const double c0 = w(rr, l) * tp(l), c1 = w(rr, kJointValues + l) * tp(l);
        b[m0](slot(l), rr) += c0;
        a[m1](rr, slot(l)) += c1;
        a[m1](slot(l), rr) += c1;
      }
      r[m1].row(rr) -= w(rr, 0) * p0 + w(rr, kJointValues) * p1;
    }
  }
  // Fixed derivatives: move their column to the right-hand side, then make the row an identity.
  const auto pin = [&](int k, int s, const Eigen::Matrix<double, 1, kMaxColumns>& value) {
    const std::size_t kk = static_cast<std::size_t>(k);
    r[kk] -= a[kk].col(s) * value;
    if (k > 0) r[kk - 1] -= b[kk - 1].col(s) * value;
    if (k + 1 < joints) r[kk + 1] -= b[kk].row(s).transpose() * value;
    a[kk].row(s).setZero();
    a[kk].col(s).setZero();
    a[kk](s, s) = 1.0;
    if (k > 0) b[kk - 1].col(s).setZero();
    if (k + 1 < joints) b[kk].row(s).setZero();
    r[kk].row(s) = value;
  };
  for (int k = 0; k < joints; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    for (int i = 1; i < kJointValues; ++i) {
      if (!fixed[kk][static_cast<std::size_t>(i)]) continue;
      Eigen::Matrix<double, 1, kMaxColumns> v = Eigen::Matrix<double, 1, kMaxColumns>::Zero();
      v.head(cols) = (*values)[kk].row(i);
      pin(k, slot(i), v);
    }
    if (k == 0) {
      for (int rr = 0; rr < q; ++rr) pin(0, rr, Eigen::Matrix<double, 1, kMaxColumns>::Zero());
    }
  }

  // Jacobi equilibration (a diagonal congruence, exact): durations from 0.05 s to 100 s spread the
  // raw entries over many decades; pivoting inside a block is only meaningful on the scaled system.
  std::vector<Vec> scale(static_cast<std::size_t>(joints), Vec::Ones());
  for (int k = 0; k < joints; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    for (int i = q; i < S; ++i) scale[kk](i) = 1.0 / std::sqrt(a[kk](i, i));
  }
  for (int k = 1; k < joints; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    for (int rr = 0; rr < q; ++rr) {
      const double sq = (a[kk].row(rr).tail(4).transpose().cwiseProduct(scale[kk].tail(4))).squaredNorm() +
                        (b[kk - 1].col(rr).tail(4).cwiseProduct(scale[kk - 1].tail(4))).squaredNorm();
      scale[kk](rr) = sq > 0.0 ? 1.0 / std::sqrt(sq) : 1.0;
    }
  }
  for (int k = 0; k < joints; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    a[kk] = scale[kk].asDiagonal() * a[kk] * scale[kk].asDiagonal();
    r[kk] = scale[kk].asDiagonal() * r[kk];
    if (k + 1 < joints) b[kk] = scale[kk].asDiagonal() * b[kk] * scale[kk + 1].asDiagonal();
  }

  // Block elimination (block Thomas): S_k = A_k - B_k-1^T S_k-1^-1 B_k-1, O(M) fixed-size blocks.
  double min_ratio = 1.0;
  std::vector<Mat> x(static_cast<std::size_t>(joints));
  Eigen::Matrix<double, S, S + kMaxColumns> rhs;
  for (int k = 0; k < joints; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    if (k > 0) {
      a[kk].noalias() -= b[kk - 1].transpose().lazyProduct(x[kk - 1]);
      r[kk].noalias() -= b[kk - 1].transpose().lazyProduct(r[kk - 1]);
    }
    rhs.template leftCols<S>() = b[kk];
    rhs.template rightCols<kMaxColumns>() = r[kk];
    const double ratio = eliminate<S, S + kMaxColumns>(&a[kk], &rhs);
    if (!(ratio > 1e-15)) return 0.0;
    min_ratio = std::min(min_ratio, ratio);
    x[kk] = rhs.template leftCols<S>();
    r[kk] = rhs.template rightCols<kMaxColumns>();
  }
  for (int k = joints - 2; k >= 0; --k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    r[kk].noalias() -= x[kk].lazyProduct(r[kk + 1]);
  }
  for (int k = 0; k < joints; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    for (int i = 1; i < kJointValues; ++i) {
      if (!fixed[kk][static_cast<std::size_t>(i)]) (*values)[kk].row(i) = scale[kk](slot(i)) * r[kk].row(slot(i)).head(cols);
    }
  }
  return min_ratio;
}
}  // namespace

std::string_view objective_name(Objective objective) {
  switch (objective) {
    case Objective::kVelocity: return "velocity";
    case Objective::kAcceleration: return "acceleration";
    case Objective::kJerk: return "jerk";
    case Objective::kSnap: return "snap";
  }
  return "unknown";
}

int minimum_degree(std::size_t waypoint_count) {
  if (waypoint_count < 2) return kMinDegree;
  const std::size_t m = waypoint_count - 1;
  // Smallest N = D + 1 with M N >= 6 M + 4, and never below kMinDegree.
  const std::size_t n = 6 + (4 + m - 1) / m;
  return std::max(kMinDegree, static_cast<int>(n) - 1);
}

PlanProblem rest_to_rest_problem(const std::vector<Eigen::Vector4d>& positions, std::vector<double> durations_s) {
  PlanProblem p;
  p.durations_s = std::move(durations_s);
  p.waypoints.resize(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const bool end = k == 0 || k + 1 == positions.size();
    for (int axis = 0; axis < kAxes; ++axis) {
      JointConstraint& c = p.waypoints[k][static_cast<std::size_t>(axis)];
      c.value[0] = positions[k](axis);
      for (int i = 1; i < kJointValues; ++i) c.fixed[static_cast<std::size_t>(i)] = end;
    }
  }
  return p;
}

PolynomialPlanner::PolynomialPlanner(int degree, Objective objective)
    : degree_(degree), objective_(objective), q_(std::max(0, 9 - degree)) {
  if (degree < kMinDegree || degree > kMaxDegree) {
    throw std::invalid_argument("degree " + std::to_string(degree) + " outside " + std::to_string(kMinDegree) + ".." +
                                std::to_string(kMaxDegree));
  }
  const int n = degree + 1;
  const int o = static_cast<int>(objective);
  // The unit-interval matrices are built once in long double: they are Hilbert-like for D = 12.
  LMat q = LMat::Zero(n, n);
  for (int i = o; i < n; ++i) {
    for (int j = o; j < n; ++j) q(i, j) = falling(i, o) * falling(j, o) / static_cast<long double>(i + j - 2 * o + 1);
  }
  LMat e = LMat::Zero(kEnds, n);
  for (int r = 0; r < kJointValues; ++r) {
    for (int j = r; j < n; ++j) {
      if (j == r) e(r, j) = falling(r, r);
      e(kJointValues + r, j) = falling(j, r);
    }
  }
  LMat g(n, kEnds);
  LMat w(0, kEnds);
  if (n >= kEnds) {
    // Degree-9 Hermite interpolant plus the null space tau^5 (1 - tau)^5 tau^j of the 10 end values,
    // whose weights minimize the cost in closed form.
    LMat a0 = LMat::Zero(n, kEnds);
    a0.topRows(kEnds) = e.leftCols(kEnds).fullPivLu().inverse();
    g = a0;
    if (n > kEnds) {
      LMat z = LMat::Zero(n, n - kEnds);
      const long double binom5[6] = {1, 5, 10, 10, 5, 1};
      for (int j = 0; j < n - kEnds; ++j) {
        for (int i = 0; i <= 5; ++i) z(5 + i + j, j) = (i % 2 ? -1.0L : 1.0L) * binom5[i];
      }
      const LMat k = z.transpose() * q * z;
      g = a0 - z * k.fullPivLu().solve(z.transpose() * q * a0);
    }
  } else {
    // Fewer than 10 coefficients: e must lie in range(E); W spans its orthogonal complement.
    Eigen::HouseholderQR<LMat> qr(e);
    const LMat full_q = qr.householderQ() * LMat::Identity(kEnds, kEnds);
    w = full_q.rightCols(kEnds - n).transpose();
    g = e.colPivHouseholderQr().solve(LMat::Identity(kEnds, kEnds));
  }
  LMat h = g.transpose() * q * g;
  if (q_ > 0) {
    // Exact on the feasible set (W^T e = 0) and makes H definite, so every block pivot is regular.
    h += h.diagonal().maxCoeff() * w.transpose() * w;
  }
  coeffs_ = g.cast<double>();
  hessian_ = h.cast<double>();
  consistency_ = w.cast<double>();
}

double PolynomialPlanner::segment_cost(const Eigen::Ref<const Eigen::VectorXd>& coefficients, double duration_s) const {
  // Long double: a^T Q a of high-degree monomials cancels heavily (see plan()).
  const int n = degree_ + 1;
  const int o = static_cast<int>(objective_);
  long double sum = 0.0L;
  for (int i = o; i < n; ++i) {
    for (int j = o; j < n; ++j) {
      sum += falling(i, o) * falling(j, o) / static_cast<long double>(i + j - 2 * o + 1) *
             static_cast<long double>(coefficients(i)) * static_cast<long double>(coefficients(j)) *
             std::pow(static_cast<long double>(duration_s), i + j - 2 * o + 1);
    }
  }
  return static_cast<double>(sum);
}

PlanResult PolynomialPlanner::plan(const PlanProblem& problem) const {
  const std::size_t joints = problem.waypoints.size();
  if (joints < 2) throw std::invalid_argument("need at least 2 waypoints, got " + std::to_string(joints));
  const std::size_t segments = joints - 1;
  if (problem.durations_s.size() != segments) {
    throw std::invalid_argument("expected " + std::to_string(segments) + " durations, got " +
                                std::to_string(problem.durations_s.size()));
  }
  for (std::size_t m = 0; m < segments; ++m) {
    const double t = problem.durations_s[m];
    if (!(std::isfinite(t) && t > 0.0)) throw std::invalid_argument("duration " + std::to_string(m) + " must be finite and > 0");
  }
  const int min_degree = minimum_degree(joints);
  if (degree_ < min_degree) {
    throw std::invalid_argument("degree " + std::to_string(degree_) + " is below the minimum " + std::to_string(min_degree) +
                                " for " + std::to_string(joints) + " waypoints");
  }
  for (const auto& wp : problem.waypoints) {
    for (const auto& c : wp) {
      for (double v : c.value) {
        if (!std::isfinite(v)) throw std::invalid_argument("non-finite waypoint value");
      }
    }
  }

  // Axes with the same fixed pattern share one factorization (x, y, z and yaw, usually).
  std::array<int, kAxes> group{{0, 0, 0, 0}};
  int groups = 0;
  for (int axis = 0; axis < kAxes; ++axis) {
    group[static_cast<std::size_t>(axis)] = -1;
    for (int other = 0; other < axis && group[static_cast<std::size_t>(axis)] < 0; ++other) {
      bool same = true;
      for (const auto& wp : problem.waypoints) same = same && wp[static_cast<std::size_t>(axis)].fixed == wp[static_cast<std::size_t>(other)].fixed;
      if (same) group[static_cast<std::size_t>(axis)] = group[static_cast<std::size_t>(other)];
    }
    if (group[static_cast<std::size_t>(axis)] < 0) group[static_cast<std::size_t>(axis)] = groups++;
  }

  const int o = static_cast<int>(objective_);
  std::vector<JointValues> joint_values(joints, JointValues::Zero(kJointValues, kAxes));
  double min_pivot_ratio = 1.0;
  for (int gi = 0; gi < groups; ++gi) {
    std::vector<int> members;
    for (int axis = 0; axis < kAxes; ++axis) {
      if (group[static_cast<std::size_t>(axis)] == gi) members.push_back(axis);
    }
    std::vector<Mask> fixed(joints);
    std::vector<JointValues> values(joints, JointValues::Zero(kJointValues, static_cast<Eigen::Index>(members.size())));
    for (std::size_t k = 0; k < joints; ++k) {
      fixed[k] = problem.waypoints[k][static_cast<std::size_t>(members[0])].fixed;
      fixed[k][0] = true;
      for (std::size_t c = 0; c < members.size(); ++c) {
        const JointConstraint& jc = problem.waypoints[k][static_cast<std::size_t>(members[c])];
        for (int i = 0; i < kJointValues; ++i) {
          values[k](i, static_cast<Eigen::Index>(c)) = fixed[k][static_cast<std::size_t>(i)] ? jc.value[static_cast<std::size_t>(i)] : 0.0;
        }
      }
    }
    double rc = 0.0;
    switch (q_) {
      case 0: rc = solve_group<4>(hessian_, consistency_, o, problem.durations_s, fixed, &values); break;
      case 1: rc = solve_group<5>(hessian_, consistency_, o, problem.durations_s, fixed, &values); break;
      case 2: rc = solve_group<6>(hessian_, consistency_, o, problem.durations_s, fixed, &values); break;
      default: rc = solve_group<7>(hessian_, consistency_, o, problem.durations_s, fixed, &values); break;
    }
    if (!(rc > 0.0)) {
      throw std::runtime_error("the fixed derivatives leave no unique solution at degree " + std::to_string(degree_));
    }
    min_pivot_ratio = std::min(min_pivot_ratio, rc);
    for (std::size_t k = 0; k < joints; ++k) {
      for (std::size_t c = 0; c < members.size(); ++c) {
        joint_values[k].col(members[c]) = values[k].col(static_cast<Eigen::Index>(c));
      }
    }
  }

  // Coefficients a = G e on the unit interval, back to local time: c_i = a_i / T^i (Eq. 22).
  const int n = degree_ + 1;
  std::vector<Segment> segs(segments);
  double cost = 0.0;
  Eigen::Matrix<double, kEnds, kAxes> e;
  Eigen::MatrixXd a(n, kAxes);
  const Eigen::Matrix<double, kEnds, kEnds> h = hessian_;
  for (std::size_t m = 0; m < segments; ++m) {
    const double t = problem.durations_s[m];
    double tp = 1.0;
    for (int i = 0; i < kJointValues; ++i, tp *= t) {
      e.row(i) = tp * joint_values[m].row(i);
      e.row(kJointValues + i) = tp * joint_values[m + 1].row(i);
    }
    a.noalias() = coeffs_.lazyProduct(e);
    // The start values are exact by construction (a_i = e_i / i!); G e would leave rounding noise.
    double factorial = 1.0;
    for (int i = 0; i < kJointValues; ++i) {
      if (i > 0) factorial *= i;
      a.row(i) = e.row(i) / factorial;
    }
    // Eq. (23) as e^T H e: the same number as a^T Q a, but Q is Hilbert-like and the monomial
    // coefficients of D = 12 reach 1e5, so a^T Q a would lose about 7 digits to cancellation.
    const double w = std::pow(t, 1 - 2 * o);
    cost += w * (e.transpose().lazyProduct(h).cwiseProduct(e.transpose())).sum();
    segs[m].duration_s = t;
    segs[m].coefficients.resize(kAxes, n);
    double ti = 1.0;
    for (int i = 0; i < n; ++i, ti /= t) segs[m].coefficients.col(i) = ti * a.row(i).transpose();
    if (!segs[m].coefficients.allFinite()) throw std::runtime_error("non-finite coefficients in segment " + std::to_string(m));
  }
  PlanResult result{PiecewisePolynomial(std::move(segs)), cost, min_pivot_ratio};
  return result;
}
}  // namespace mavstack::trajectory
