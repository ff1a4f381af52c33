#include "mavstack/trajectory/polynomial_planner.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

namespace mavstack::trajectory {
namespace {
constexpr unsigned kSeed = 20130611;
constexpr int kCases = 60;
constexpr double kRoundingTol = 1e-9;  // of the evaluation scale; observed up to 2e-10 at D = 10
using LMat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LVec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

long double falling(int k, int n) {
  long double f = 1.0L;
  for (int i = 0; i < n; ++i) f *= k - i;
  return f;
}

// Independent reference (test only): one dense KKT over all physical coefficients of one axis, in
// local time t in [0, T_m], solved in long double. Returns the Eq. (23) cost of that axis.
long double dense_kkt_cost(const PlanProblem& p, int axis, int degree, int o) {
  const int n = degree + 1;
  const int segs = static_cast<int>(p.durations_s.size());
  const int vars = segs * n;
  std::vector<std::vector<long double>> rows;
  std::vector<long double> rhs;
  const auto deriv_row = [&](int m, int d, long double t, long double sign, std::vector<long double>* row) {
    for (int k = d; k < n; ++k) (*row)[static_cast<std::size_t>(m * n + k)] += sign * falling(k, d) * std::pow(t, k - d);
  };
  for (int k = 0; k <= segs; ++k) {
    const JointConstraint& c = p.waypoints[static_cast<std::size_t>(k)][static_cast<std::size_t>(axis)];
    for (int d = 0; d < kJointValues; ++d) {
      const bool fixed = c.fixed[static_cast<std::size_t>(d)];
      // Fixed values on each side of the joint; free ones continuous across it (Eqs. 24-25).
      if (fixed) {
        if (k > 0) {
          std::vector<long double> row(static_cast<std::size_t>(vars), 0.0L);
          deriv_row(k - 1, d, p.durations_s[static_cast<std::size_t>(k) - 1], 1.0L, &row);
          rows.push_back(row);
          rhs.push_back(c.value[static_cast<std::size_t>(d)]);
        }
        if (k < segs) {
          std::vector<long double> row(static_cast<std::size_t>(vars), 0.0L);
          deriv_row(k, d, 0.0L, 1.0L, &row);
          rows.push_back(row);
          rhs.push_back(c.value[static_cast<std::size_t>(d)]);
        }
      } else if (k > 0 && k < segs) {
        std::vector<long double> row(static_cast<std::size_t>(vars), 0.0L);
        deriv_row(k - 1, d, p.durations_s[static_cast<std::size_t>(k) - 1], 1.0L, &row);
        deriv_row(k, d, 0.0L, -1.0L, &row);
        rows.push_back(row);
        rhs.push_back(0.0L);
      }
    }
  }
  const int cons = static_cast<int>(rows.size());
  LMat kkt = LMat::Zero(vars + cons, vars + cons);
  LVec b = LVec::Zero(vars + cons);
  for (int m = 0; m < segs; ++m) {
    const long double t = p.durations_s[static_cast<std::size_t>(m)];
    for (int i = o; i < n; ++i) {
      for (int j = o; j < n; ++j) {
        kkt(m * n + i, m * n + j) = 2.0L * falling(i, o) * falling(j, o) * std::pow(t, i + j - 2 * o + 1) / (i + j - 2 * o + 1);
      }
    }
  }
  for (int r = 0; r < cons; ++r) {
    for (int j = 0; j < vars; ++j) {
      kkt(vars + r, j) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(j)];
      kkt(j, vars + r) = kkt(vars + r, j);
    }
    b(vars + r) = rhs[static_cast<std::size_t>(r)];
  }
  const LVec x = kkt.partialPivLu().solve(b);  // no rank threshold: the entries span many decades
  return 0.5L * x.head(vars).dot(kkt.topLeftCorner(vars, vars) * x.head(vars));
}

struct RandomCase {
  PlanProblem problem;
  int degree;
  Objective objective;
};

RandomCase random_case(std::mt19937& rng, double t_min, double t_max) {
  std::uniform_int_distribution<int> segs(1, 7), deg(6, 12), obj(1, 4);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), dur(t_min, t_max), coin(0.0, 1.0);
  RandomCase c;
  const int m = segs(rng);
  c.degree = std::max(deg(rng), minimum_degree(static_cast<std::size_t>(m) + 1));
  c.objective = static_cast<Objective>(obj(rng));
  std::vector<Eigen::Vector4d> wps;
  std::vector<double> durations;
  for (int k = 0; k <= m; ++k) wps.emplace_back(pos(rng), pos(rng), pos(rng), pos(rng));
  for (int k = 0; k < m; ++k) durations.push_back(dur(rng));
  c.problem = rest_to_rest_problem(wps, durations);
  // Sometimes a non-zero end velocity and, at D >= 9 (where a joint may be pinned), a fixed intermediate
  // acceleration: Eq. (24) with given values.
  if (coin(rng) < 0.3) {
    for (int axis = 0; axis < 3; ++axis) c.problem.waypoints[0][static_cast<std::size_t>(axis)].value[1] = pos(rng);
  }
  if (m >= 2 && c.degree >= 9 && coin(rng) < 0.3) {
    for (int axis = 0; axis < 3; ++axis) {
      JointConstraint& jc = c.problem.waypoints[1][static_cast<std::size_t>(axis)];
      jc.fixed[2] = true;
      jc.value[2] = pos(rng);
    }
  }
  return c;
}

// Worst error of the fixed values and of continuity (derivatives 0..4) at the joints, relative to
// the rounding scale of evaluating the monomials: sum_k |k!/(k-d)! c_k T^(k-d)| over both sides. A
// double-precision monomial representation of degree 12 cannot do better than eps times that scale.
double worst_constraint_error(const PlanProblem& p, const PiecewisePolynomial& traj) {
  double worst = 0.0;
  const auto& segs = traj.segments();
  const auto eval = [&](std::size_t m, int axis, double t, double* value, double* scale) {
    const auto& c = segs[m].coefficients;
    const int n = static_cast<int>(c.cols());
    for (int d = 0; d < 5; ++d) {
      value[d] = 0.0;
      scale[d] = 0.0;
      for (int k = d; k < n; ++k) {
        double f = 1.0;
        for (int i = 0; i < d; ++i) f *= k - i;
        value[d] += f * c(axis, k) * std::pow(t, k - d);
        scale[d] += std::abs(f * c(axis, k) * std::pow(segs[m].duration_s, k - d));
      }
    }
  };
  for (std::size_t k = 0; k <= segs.size(); ++k) {
    for (int axis = 0; axis < kAxes; ++axis) {
      double left[5] = {0, 0, 0, 0, 0}, right[5] = {0, 0, 0, 0, 0}, ls[5] = {0, 0, 0, 0, 0}, rs[5] = {0, 0, 0, 0, 0};
      if (k > 0) eval(k - 1, axis, segs[k - 1].duration_s, left, ls);
      if (k < segs.size()) eval(k, axis, 0.0, right, rs);
      const JointConstraint& c = p.waypoints[k][static_cast<std::size_t>(axis)];
      for (int d = 0; d < 5; ++d) {
        const double scale = ls[d] + rs[d] + std::abs(c.value[static_cast<std::size_t>(d)]) + 1e-300;
        if (k > 0 && k < segs.size()) worst = std::max(worst, std::abs(left[d] - right[d]) / scale);
        if (c.fixed[static_cast<std::size_t>(d)]) {
          if (k > 0) worst = std::max(worst, std::abs(left[d] - c.value[static_cast<std::size_t>(d)]) / scale);
          if (k < segs.size()) worst = std::max(worst, std::abs(right[d] - c.value[static_cast<std::size_t>(d)]) / scale);
        }
      }
    }
  }
  return worst;
}

// Counting: M (D + 1) coefficients must cover 10 end and 6 (M - 1) joint constraints (and D >= 6).
TEST(MinimumDegree, MatchesConstraintCount) {
  EXPECT_EQ(minimum_degree(2), 9);
  EXPECT_EQ(minimum_degree(3), 7);
  EXPECT_EQ(minimum_degree(4), 7);
  EXPECT_EQ(minimum_degree(5), 6);
  EXPECT_EQ(minimum_degree(1000), 6);
  for (std::size_t m = 1; m < 50; ++m) {
    const int d = minimum_degree(m + 1);
    EXPECT_GE(static_cast<double>(m) * (d + 1), 6.0 * m + 4.0) << m;
    if (d > kMinDegree) {
      EXPECT_LT(static_cast<double>(m) * d, 6.0 * m + 4.0) << m;
    }
  }
}

// One rest-to-rest segment at D = 9 is fully determined: the 9th-order smoothstep
// L (126 s^5 - 420 s^6 + 540 s^7 - 315 s^8 + 70 s^9), s = t / T, whatever o.
TEST(PolynomialPlanner, SingleSegmentDegreeNineIsTheSmoothstep) {
  constexpr double kLength = 3.0, kT = 2.0;
  const double expected[10] = {0, 0, 0, 0, 0, 126, -420, 540, -315, 70};
  for (int o = 1; o <= 4; ++o) {
    const PolynomialPlanner planner(9, static_cast<Objective>(o));
    const PlanResult r = planner.plan(rest_to_rest_problem({Eigen::Vector4d::Zero(), Eigen::Vector4d(kLength, 0, 0, 0)}, {kT}));
    const auto& c = r.trajectory.segments()[0].coefficients;
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(c(0, k) * std::pow(kT, k), kLength * expected[k], 1e-9) << "o " << o << " k " << k;
    EXPECT_NEAR(c.row(1).norm() + c.row(2).norm() + c.row(3).norm(), 0.0, 1e-12);
  }
}

// Random cases, D = 6..12, o = 1..4: fixed values hold, derivatives 0..4 continuous at every joint.
TEST(PolynomialPlanner, ConstraintsAndContinuityHoldOnRandomCases) {
  std::mt19937 rng(kSeed);
  for (int i = 0; i < kCases; ++i) {
    const RandomCase c = random_case(rng, 0.2, 4.0);
    const PlanResult r = PolynomialPlanner(c.degree, c.objective).plan(c.problem);
    EXPECT_LT(worst_constraint_error(c.problem, r.trajectory), kRoundingTol)
        << "case " << i << " D " << c.degree << " o " << static_cast<int>(c.objective) << " M " << c.problem.durations_s.size();
  }
}

// With fixed times the banded solve is the optimum: it equals the dense KKT of the same problem.
TEST(PolynomialPlanner, CostEqualsDenseKktReference) {
  std::mt19937 rng(kSeed + 1);
  for (int i = 0; i < kCases; ++i) {
    const RandomCase c = random_case(rng, 0.5, 2.0);
    const PolynomialPlanner planner(c.degree, c.objective);
    const PlanResult r = planner.plan(c.problem);
    long double reference = 0.0L;
    for (int axis = 0; axis < kAxes; ++axis) reference += dense_kkt_cost(c.problem, axis, c.degree, static_cast<int>(c.objective));
    EXPECT_LT(std::abs(r.cost - static_cast<double>(reference)) / static_cast<double>(reference), 1e-8)
        << "case " << i << " D " << c.degree << " o " << static_cast<int>(c.objective) << " M " << c.problem.durations_s.size()
        << " cost " << r.cost << " reference " << static_cast<double>(reference);
    // The reported cost is Eq. (23) of the returned coefficients.
    double recomputed = 0.0;
    for (const Segment& s : r.trajectory.segments()) {
      for (int axis = 0; axis < kAxes; ++axis) recomputed += planner.segment_cost(s.coefficients.row(axis).transpose(), s.duration_s);
    }
    EXPECT_NEAR(recomputed, r.cost, 1e-8 * r.cost);
  }
}

// Durations spanning 0.05 s .. 100 s in one problem (0.05 s next to 100 s) at D = 6..12: constraints
// hold to 1e-6 of the evaluation scale (observed <= 1e-7) and the equilibrated block pivots stay
// regular (pivot ratio > 1e-15; observed >= 5.8e-8, at D = 6).
TEST(PolynomialPlanner, SoundForDurationsFromFiftyMillisecondsToHundredSeconds) {
  std::mt19937 rng(kSeed + 2);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), log_t(std::log(0.05), std::log(100.0));
  for (int degree = kMinDegree; degree <= kMaxDegree; ++degree) {
    for (int o = 1; o <= 4; ++o) {
      std::vector<Eigen::Vector4d> wps;
      std::vector<double> durations = {0.05, 100.0};
      for (int k = 0; k < 6; ++k) durations.push_back(std::exp(log_t(rng)));
      for (std::size_t k = 0; k <= durations.size(); ++k) wps.emplace_back(pos(rng), pos(rng), pos(rng), pos(rng));
      const PlanProblem p = rest_to_rest_problem(wps, durations);
      const PlanResult r = PolynomialPlanner(degree, static_cast<Objective>(o)).plan(p);
      EXPECT_LT(worst_constraint_error(p, r.trajectory), 1e-6) << "D " << degree << " o " << o;
      EXPECT_GT(r.min_pivot_ratio, 1e-15) << "D " << degree << " o " << o;
    }
  }
}

// A degree below the count of constraints is refused with the minimum in the message.
TEST(PolynomialPlanner, RejectsDegreeBelowMinimum) {
  const PolynomialPlanner planner(8, Objective::kJerk);
  try {
    planner.plan(rest_to_rest_problem({Eigen::Vector4d::Zero(), Eigen::Vector4d::Ones()}, {1.0}));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("below the minimum 9 for 2 waypoints"), std::string::npos) << e.what();
  }
  EXPECT_THROW(PolynomialPlanner(5, Objective::kJerk), std::invalid_argument);
  EXPECT_THROW(PolynomialPlanner(13, Objective::kJerk), std::invalid_argument);
}

// Pinning every derivative at an intermediate joint at D = 7 over-determines its segments: refused.
TEST(PolynomialPlanner, RejectsOverDeterminedFixedDerivatives) {
  PlanProblem p = rest_to_rest_problem({Eigen::Vector4d::Zero(), Eigen::Vector4d::Ones(), Eigen::Vector4d(2, 0, 0, 0)},
                                       {1.0, 1.0});
  for (int axis = 0; axis < kAxes; ++axis) p.waypoints[1][static_cast<std::size_t>(axis)].fixed = {{true, true, true, true, true}};
  EXPECT_THROW(PolynomialPlanner(7, Objective::kSnap).plan(p), std::runtime_error);
}
}  // namespace
}  // namespace mavstack::trajectory
