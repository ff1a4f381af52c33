#include "mavstack/trajectory/time_allocation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mavstack::trajectory {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTight = 0.99;      // every segment's tightest limit reached to 1 % (ordinary paths)
constexpr int kSamplesPerSegment = 2000;

DerivativeLimits limits(double v, double a, double j = kInf, double s = kInf) { return DerivativeLimits{{{v, a, j, s}}}; }

struct Metrics {
  double path_length{0.0};
  double peak_speed{0.0};
  double jerk_squared_integral{0.0};
  int jerk_sign_changes{0};
};

// Dense sampling, independent of the Bernstein bounds: every limit holds on every axis.
void expect_limits_hold(const PiecewisePolynomial& traj, const DerivativeLimits& lim, const std::string& name) {
  for (const Segment& s : traj.segments()) {
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Matrix<double, 1, Eigen::Dynamic> row = s.coefficients.row(axis);
      for (int i = 0; i <= kSamplesPerSegment; ++i) {
        double d[5];
        evaluate_derivatives(row.data(), static_cast<int>(row.size()), s.duration_s * i / kSamplesPerSegment, d, 5);
        for (int n = 1; n <= 4; ++n) {
          ASSERT_LE(std::abs(d[n]), lim.max[static_cast<std::size_t>(n - 1)] * (1.0 + 1e-9)) << name << " n " << n;
        }
      }
    }
  }
}

Metrics metrics(const PiecewisePolynomial& traj) {
  Metrics m;
  constexpr int kSteps = 20000;
  const double dt = traj.duration() / kSteps;
  Eigen::Vector3d previous = traj.sample(0.0).p_W;
  Eigen::Vector2d last_jerk = Eigen::Vector2d::Zero();
  for (int i = 1; i <= kSteps; ++i) {
    const FlatState s = traj.sample(dt * i);
    m.path_length += (s.p_W - previous).norm();
    previous = s.p_W;
    m.peak_speed = std::max(m.peak_speed, s.v_W.norm());
    m.jerk_squared_integral += s.j_W.squaredNorm() * dt;
    for (int axis = 0; axis < 2; ++axis) {
      if (s.j_W[axis] * last_jerk[axis] < 0.0) ++m.jerk_sign_changes;
      if (s.j_W[axis] != 0.0) last_jerk[axis] = s.j_W[axis];
    }
  }
  return m;
}

PlanResult allocate(const std::vector<Eigen::Vector4d>& wps, Objective o, const DerivativeLimits& lim,
                    TimeAllocationReport* report, int degree = 10) {
  return allocate_times(PolynomialPlanner(degree, o), rest_to_rest_problem(wps, {}), lim, {}, report);
}

const std::vector<Eigen::Vector4d> kSquare = {{0, 0, 1, 0}, {1.5, 0, 1, 0}, {1.5, 1.5, 1, 0}, {0, 1.5, 1, 0}, {0, 0, 1, 0}};

// Sec. V diagonal: 3 m at 2 m/s and 2.5 m/s^2 per axis; z stays exactly at its height, the binding
// limit is met.
TEST(TimeAllocation, PaperDiagonalMeetsItsLimitsAndKeepsHeight) {
  const DerivativeLimits lim = limits(2.0, 2.5);
  TimeAllocationReport report;
  const double h = 3.0 / std::sqrt(2.0);
  const PlanResult r = allocate({{0, 0, 1, 0}, {h, h, 1, 0}}, Objective::kJerk, lim, &report);
  expect_limits_hold(r.trajectory, lim, "diagonal");
  EXPECT_TRUE(report.converged);
  EXPECT_GE(report.min_tightness, kTight);
  const auto& c = r.trajectory.segments()[0].coefficients;
  EXPECT_DOUBLE_EQ(c(2, 0), 1.0);
  EXPECT_LT(c.row(2).tail(c.cols() - 1).cwiseAbs().maxCoeff(), 1e-12);
  const FlatState end = r.trajectory.sample(r.trajectory.duration());
  EXPECT_NEAR((end.p_W - Eigen::Vector3d(h, h, 1)).norm(), 0.0, 1e-9);
}

// Sec. V, Figs. 7-8: the 1.5 m square, start and end at a corner at rest, under the same limits for
// o = acceleration, jerk, snap. Acceleration: shortest path, most jerk sign changes (oscillation);
// snap: smoothest (least integrated squared jerk), longest path, fastest; jerk in between.
TEST(TimeAllocation, PaperSquareReproducesFigures7And8) {
  const DerivativeLimits lim = limits(2.0, 2.5);
  std::array<Metrics, 3> m;
  const Objective objectives[3] = {Objective::kAcceleration, Objective::kJerk, Objective::kSnap};
  for (int i = 0; i < 3; ++i) {
    TimeAllocationReport report;
    const PlanResult r = allocate(kSquare, objectives[i], lim, &report);
    expect_limits_hold(r.trajectory, lim, std::string(objective_name(objectives[i])));
    m[static_cast<std::size_t>(i)] = metrics(r.trajectory);
  }
  const Metrics& acc = m[0];
  const Metrics& jerk = m[1];
  const Metrics& snap = m[2];
  EXPECT_LT(acc.path_length, jerk.path_length);
  EXPECT_LT(jerk.path_length, snap.path_length);
  EXPECT_GT(acc.jerk_sign_changes, 2 * jerk.jerk_sign_changes);
  EXPECT_GT(acc.jerk_sign_changes, 2 * snap.jerk_sign_changes);
  EXPECT_GT(acc.jerk_squared_integral, jerk.jerk_squared_integral);
  EXPECT_GT(jerk.jerk_squared_integral, snap.jerk_squared_integral);
  EXPECT_LT(acc.peak_speed, jerk.peak_speed);
  EXPECT_LT(jerk.peak_speed, snap.peak_speed);
}

// Sec. V outdoors: 15 m x 15 m square at 4 m up to 4 m/s: the speed limit binds on every segment.
TEST(TimeAllocation, FifteenMetreSquareAtFourMetresReachesFourMetresPerSecond) {
  const DerivativeLimits lim = limits(4.0, 2.5);
  TimeAllocationReport report;
  const PlanResult r = allocate({{0, 0, 4, 0}, {15, 0, 4, 0}, {15, 15, 4, 0}, {0, 15, 4, 0}, {0, 0, 4, 0}},
                                Objective::kJerk, lim, &report);
  expect_limits_hold(r.trajectory, lim, "square15");
  EXPECT_TRUE(report.converged);
  EXPECT_GE(report.min_tightness, kTight);
  for (const auto& p : segment_peaks(r.trajectory)) EXPECT_GE(p[0], kTight * 4.0);
}

// One planning case of the tests below: waypoints [x, y, z, yaw], objective, limits.
struct Case {
  const char* name;
  std::vector<Eigen::Vector4d> wps;
  Objective o;
  DerivativeLimits lim;
};

// Ordinary paths (the square for o = acceleration and jerk, evenly spaced collinear points, a fast
// 3-D loop at 3.5 m/s with a jerk limit too): every limit holds and every segment's tightest limit
// is within 1 % of reached.
TEST(TimeAllocation, EverySegmentNearlyReachesItsTightestLimit) {
  const std::vector<Case> cases = {
      {"square_acceleration", kSquare, Objective::kAcceleration, limits(2.0, 2.5)},
      {"square_jerk", kSquare, Objective::kJerk, limits(2.0, 2.5)},
      {"collinear", {{0, 0, 1, 0}, {1, 0, 1, 0}, {2, 0, 1, 0}, {3, 0, 1, 0}, {4, 0, 1, 0}, {5, 0, 1, 0}}, Objective::kJerk, limits(2.0, 2.5)},
      {"fast_3d", {{0, 0, 1, 0}, {4, 0, 2, 0}, {4, 4, 1, 0}, {0, 4, 2, 0}, {0, 0, 1, 0}}, Objective::kJerk, limits(3.5, 5.0, 15.0)},
  };
  for (const Case& c : cases) {
    TimeAllocationReport report;
    const PlanResult r = allocate(c.wps, c.o, c.lim, &report);
    expect_limits_hold(r.trajectory, c.lim, c.name);
    EXPECT_TRUE(report.converged) << c.name;
    EXPECT_GE(report.min_tightness, kTight) << c.name;
  }
}

// Paths on which the literal iteration diverges (a long segment's overshoot grows when it is
// lengthened): unevenly spaced collinear points, a 32-waypoint random 3-D path (all four limits too),
// the 1.5 m square for snap. The safeguarded iteration ends with every limit holding, the binding
// limit met exactly somewhere (global tightest = 1) and no slower than the scaled initial guess.
TEST(TimeAllocation, DivergentPathsConvergeToFeasibleTightTrajectories) {
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<Eigen::Vector4d> random32;
  for (int i = 0; i < 32; ++i) random32.emplace_back(u(rng), u(rng), u(rng) + 6.0, 0.0);
  const std::vector<Case> cases = {
      {"collinear_uneven", {{0, 0, 1, 0}, {0.2, 0, 1, 0}, {3, 0, 1, 0}, {3.3, 0, 1, 0}, {8, 0, 1, 0}}, Objective::kJerk, limits(2.0, 2.5)},
      {"random32", random32, Objective::kJerk, limits(2.0, 2.5)},
      {"random32_all_limits", random32, Objective::kSnap, limits(3.5, 4.0, 20.0, 100.0)},
      {"square_snap", kSquare, Objective::kSnap, limits(2.0, 2.5)},
  };
  for (const Case& c : cases) {
    const PolynomialPlanner planner(10, c.o);
    TimeAllocationReport report;
    const PlanResult r = allocate_times(planner, rest_to_rest_problem(c.wps, {}), c.lim, {}, &report);
    expect_limits_hold(r.trajectory, c.lim, c.name);
    EXPECT_LT(report.iterations, TimeAllocationOptions{}.max_iterations) << c.name;
    double global = 0.0;
    const auto peaks = segment_peaks(r.trajectory);
    for (const auto& p : peaks) {
      for (int n = 1; n <= 4; ++n) global = std::max(global, std::pow(p[static_cast<std::size_t>(n - 1)] / c.lim.max[static_cast<std::size_t>(n - 1)], 1.0 / n));
    }
    EXPECT_NEAR(global, 1.0, 1e-5) << c.name;
    // No slower than one iteration of allocation: the first globally scaled iterate.
    TimeAllocationOptions one;
    one.max_iterations = 0;
    TimeAllocationReport first;
    allocate_times(planner, rest_to_rest_problem(c.wps, {}), c.lim, one, &first);
    EXPECT_LE(report.total_time_s, first.total_time_s) << c.name;
  }
}

// No finite limit and coincident waypoints are refused.
TEST(TimeAllocation, RejectsMissingLimitsAndCoincidentWaypoints) {
  const PolynomialPlanner planner(10, Objective::kJerk);
  EXPECT_THROW(allocate_times(planner, rest_to_rest_problem(kSquare, {}), DerivativeLimits{}), std::invalid_argument);
  EXPECT_THROW(allocate_times(planner, rest_to_rest_problem({{0, 0, 1, 0}, {0, 0, 1, 0}}, {}), limits(1.0, 1.0)),
               std::invalid_argument);
}
}  // namespace
}  // namespace mavstack::trajectory
