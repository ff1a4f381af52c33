#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::trajectory {
namespace {
// Derivatives of t^5 at t = 2: 32, 80, 160, 240, 240 (exact in binary).
TEST(EvaluateDerivatives, MonomialMatchesCalculus) {
  const double c[6] = {0, 0, 0, 0, 0, 1};
  double d[5];
  evaluate_derivatives(c, 6, 2.0, d, 5);
  EXPECT_DOUBLE_EQ(d[0], 32.0);
  EXPECT_DOUBLE_EQ(d[1], 80.0);
  EXPECT_DOUBLE_EQ(d[2], 160.0);
  EXPECT_DOUBLE_EQ(d[3], 240.0);
  EXPECT_DOUBLE_EQ(d[4], 240.0);
}

// Random segments: samples in random order equal direct evaluation in the right segment's local time;
// before the start and after the end the trajectory holds at rest.
TEST(PiecewisePolynomial, SamplesMatchDirectEvaluationInAnyOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), dur(0.05, 3.0);
  std::vector<Segment> segs(7);
  std::vector<double> starts;
  double t0 = 0.0;
  for (auto& s : segs) {
    s.duration_s = dur(rng);
    s.coefficients = Eigen::Matrix<double, 4, Eigen::Dynamic>::NullaryExpr(4, 11, [&] { return u(rng); });
    starts.push_back(t0);
    t0 += s.duration_s;
  }
  const PiecewisePolynomial traj(segs);
  EXPECT_NEAR(traj.duration(), t0, 1e-12);
  std::uniform_real_distribution<double> when(0.0, t0);
  for (int i = 0; i < 500; ++i) {
    const double t = when(rng);
    std::size_t m = 0;
    while (m + 1 < segs.size() && t >= starts[m + 1]) ++m;
    const FlatState s = traj.sample(t);
    double d[5];
    Eigen::Matrix<double, 1, Eigen::Dynamic> row = segs[m].coefficients.row(1);
    evaluate_derivatives(row.data(), 11, t - starts[m], d, 5);
    EXPECT_NEAR(s.p_W.y(), d[0], 1e-12);
    EXPECT_NEAR(s.j_W.y(), d[3], 1e-9);
    EXPECT_EQ(traj.locate(t), m);
  }
  const FlatState end = traj.sample(t0 + 5.0);
  EXPECT_EQ(end.v_W.norm(), 0.0);
  EXPECT_NEAR(end.p_W.x(), traj.sample(t0 - 1e-12).p_W.x(), 1e-9);
  EXPECT_EQ(traj.sample(-1.0).a_W.norm(), 0.0);
}

// Durations must be positive and finite; coefficients finite.
TEST(PiecewisePolynomial, RejectsBadSegments) {
  Segment s;
  s.duration_s = 0.0;
  s.coefficients = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, 3);
  EXPECT_THROW(PiecewisePolynomial(std::vector<Segment>{s}), std::invalid_argument);
  s.duration_s = 1.0;
  s.coefficients(2, 1) = std::nan("");
  EXPECT_THROW(PiecewisePolynomial(std::vector<Segment>{s}), std::invalid_argument);
  EXPECT_THROW(PiecewisePolynomial(std::vector<Segment>{}), std::invalid_argument);
}
}  // namespace
}  // namespace mavstack::trajectory
