#include "mavstack/trajectory/segment_extrema.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::trajectory {
namespace {
constexpr unsigned kSeed = 4242;
constexpr double kTol = 1e-6;

// p(t) = t (1 - t) on [0, 1]: max |p| = 1/4 at t = 1/2 (interior), max |p'| = 1 at the ends.
TEST(MaxAbsDerivative, ParabolaPeakAndSlope) {
  const double c[3] = {0.0, 1.0, -1.0};
  EXPECT_NEAR(max_abs_derivative(c, 3, 1.0, 0, kTol), 0.25, 0.25 * kTol);
  EXPECT_NEAR(max_abs_derivative(c, 3, 1.0, 1, kTol), 1.0, kTol);
  EXPECT_DOUBLE_EQ(max_abs_derivative(c, 3, 1.0, 2, kTol), 2.0);
  EXPECT_DOUBLE_EQ(max_abs_derivative(c, 3, 1.0, 3, kTol), 0.0);
}

// p(t) = 1 - 3 (t - 0.53)^2 peaks at 1 between the start-up grid points 0.5 and 0.5625 (where it
// is 0.9973 and 0.9970) and well above its ends: the subdivision finds the interior maximum.
TEST(MaxAbsDerivative, FindsInteriorPeakBetweenGridPoints) {
  const double t0 = 0.53, k = 3.0;
  const double c[3] = {1.0 - k * t0 * t0, 2.0 * k * t0, -k};
  EXPECT_NEAR(max_abs_derivative(c, 3, 1.0, 0, kTol), 1.0, kTol);
}

// Random degree-12 polynomials on random durations: the bound is never below a dense sample maximum
// and at most (1 + tol) above the true maximum (dense sampling plus the bound's own tolerance).
TEST(MaxAbsDerivative, CertifiedBoundOnRandomPolynomials) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), dur(0.05, 10.0);
  for (int i = 0; i < 200; ++i) {
    double c[13];
    const double t = dur(rng);
    for (int k = 0; k < 13; ++k) c[k] = u(rng) / std::pow(t, k);  // O(1) on the unit interval
    for (int n = 0; n <= 4; ++n) {
      const double bound = max_abs_derivative(c, 13, t, n, kTol);
      double sampled = 0.0;
      constexpr int kSamples = 20000;
      for (int s = 0; s <= kSamples; ++s) {
        double d[5];
        evaluate_derivatives(c, 13, t * s / kSamples, d, 5);
        sampled = std::max(sampled, std::abs(d[n]));
      }
      EXPECT_GE(bound, sampled * (1.0 - 1e-12)) << "case " << i << " n " << n;
      EXPECT_LE(bound, sampled * (1.0 + 10.0 * kTol) + 1e-9 * std::pow(t, -n)) << "case " << i << " n " << n;
    }
  }
}
}  // namespace
}  // namespace mavstack::trajectory
