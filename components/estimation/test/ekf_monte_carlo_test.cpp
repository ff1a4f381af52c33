// Consistency of the EKF on the simulated FireFly (Sec. V conditions: 1 kHz ADIS16448-like IMU,
// 20 Hz pose with 1 cm / 0.5 deg noise): NEES and NIS over Monte-Carlo runs inside their 95%
// chi-square bounds, for hover and an aggressive circle with yaw wrap-around; bias convergence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "ekf_sim_harness.hpp"

namespace mavstack::estimation::test {
namespace {

constexpr int kRuns = 50;             // Monte-Carlo runs per case
constexpr double kDurationS = 10.0;   // per run (s)
constexpr double kNeesDof = kCoreDim;
constexpr double kNisDof = 6.0;
constexpr double kGateProbability = 0.999;  // EkfConfig::gate_chi2 = chi2(6) at 99.9%
// Consecutive checks are correlated in time, so each check is an independent 95% test only
// marginally: demand 80% of the checks inside (the expected fraction is 95%).
constexpr double kMinFractionInside = 0.8;

struct Consistency {
  double mean_anees{0.0}, fraction_nees_inside{0.0};
  double mean_anis{0.0}, fraction_nis_inside{0.0};
  int nees_checks{0}, nis_checks{0};
};

// True initial biases drawn from the filter's priors, so that the prior covariance is the truth's
// spread (a condition of the NEES test).
RunOptions monte_carlo_options(Manoeuvre m, int run) {
  RunOptions o;
  o.manoeuvre = m;
  o.duration_s = kDurationS;
  o.sim.seed = static_cast<std::uint64_t>(1000 + run);
  std::mt19937 rng(static_cast<unsigned>(run));
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    o.sim.imu.gyro_initial_bias[i] = o.ekf.init.gyro_bias_sigma_rad_s * n01(rng);
    o.sim.imu.accel_initial_bias[i] = o.ekf.init.accel_bias_sigma_m_s2 * n01(rng);
  }
  return o;
}

Consistency monte_carlo(Manoeuvre m) {
  std::map<std::uint64_t, std::vector<double>> nees, nis;  // by stamp, over runs
  std::uint64_t outliers = 0, gated = 0;
  for (int r = 0; r < kRuns; ++r) {
    const Flight run = fly(monte_carlo_options(m, r));
    outliers += run.stats.poses_outliers;
    gated += run.stats.poses_outliers + run.stats.poses_fused;
    EXPECT_EQ(run.stats.reinitializations, 0u) << "run " << r;
    double min_z = 1e9;  // the manoeuvre itself stays clear of the ground
    for (const Sample& s : run.samples) {
      if (s.truth.stamp_ns > 2000 * kMs) min_z = std::min(min_z, s.truth.p_W.z());
    }
    EXPECT_GT(min_z, 0.3) << "run " << r;
    for (const Sample& s : run.samples) {
      if (s.nees >= 0.0) nees[s.truth.stamp_ns].push_back(s.nees);
    }
    for (const NisSample& s : run.nis) {
      if (s.stamp_ns >= 2000 * kMs) nis[s.stamp_ns].push_back(s.nis);
    }
  }
  // A consistent filter gates out 1 - 99.9% of good poses: Poisson, mean + 4 sigma + 1.
  const double expected_outliers = (1.0 - kGateProbability) * static_cast<double>(gated);
  EXPECT_LE(static_cast<double>(outliers), expected_outliers + 4.0 * std::sqrt(expected_outliers) + 1.0);
  std::printf("[ stats    ] outliers %llu of %llu gated poses (expected %.1f)\n",
              static_cast<unsigned long long>(outliers), static_cast<unsigned long long>(gated),
              expected_outliers);
  // N * ANEES ~ chi2(N * dof) for a consistent filter (Bar-Shalom, Sec. 5.4).
  const auto check = [](const std::map<std::uint64_t, std::vector<double>>& values, double dof,
                        double* mean, double* fraction, int* checks) {
    const double n = kRuns;
    const double lo = chi2_quantile(n * dof, -kZ975) / n, hi = chi2_quantile(n * dof, kZ975) / n;
    int inside = 0, total = 0;
    double sum = 0.0;
    for (const auto& [stamp, v] : values) {
      if (static_cast<int>(v.size()) != kRuns) continue;
      double a = 0.0;
      for (double x : v) a += x;
      a /= n;
      sum += a;
      ++total;
      if (a >= lo && a <= hi) ++inside;
    }
    *checks = total;
    *mean = total > 0 ? sum / total : 0.0;
    *fraction = total > 0 ? static_cast<double>(inside) / total : 0.0;
    // The time mean of identically distributed ANEES has at most the variance of one: the
    // single-time bounds hold for it too (conservatively).
    EXPECT_GT(*mean, lo);
    EXPECT_LT(*mean, hi);
    return std::make_pair(lo, hi);
  };
  Consistency c;
  const auto nees_bounds = check(nees, kNeesDof, &c.mean_anees, &c.fraction_nees_inside, &c.nees_checks);
  const auto nis_bounds = check(nis, kNisDof, &c.mean_anis, &c.fraction_nis_inside, &c.nis_checks);
  std::printf("[ stats    ] %d runs x %.0f s: ANEES mean %.2f (95%% bounds %.2f..%.2f, %d checks, %.0f%% "
              "inside), ANIS mean %.2f (bounds %.2f..%.2f, %d checks, %.0f%% inside)\n",
              kRuns, kDurationS, c.mean_anees, nees_bounds.first, nees_bounds.second,
              c.nees_checks, 100.0 * c.fraction_nees_inside, c.mean_anis, nis_bounds.first,
              nis_bounds.second, c.nis_checks, 100.0 * c.fraction_nis_inside);
  return c;
}

// Hover after take-off from rest: NEES (15 dof) and NIS (6 dof) consistent.
TEST(EkfMonteCarlo, HoverNeesAndNisInsideChiSquareBounds) {
  const Consistency c = monte_carlo(Manoeuvre::kHover);
  EXPECT_GE(c.nees_checks, 70);
  EXPECT_GE(c.fraction_nees_inside, kMinFractionInside);
  EXPECT_GE(c.fraction_nis_inside, kMinFractionInside);
}

// A 3 m/s circle with 6 m/s^2 centripetal acceleration and continuous yaw: still consistent.
TEST(EkfMonteCarlo, AggressiveCircleNeesAndNisInsideChiSquareBounds) {
  const Consistency c = monte_carlo(Manoeuvre::kCircle);
  EXPECT_GE(c.nees_checks, 70);
  EXPECT_GE(c.fraction_nees_inside, kMinFractionInside);
  EXPECT_GE(c.fraction_nis_inside, kMinFractionInside);
}

}  // namespace
}  // namespace mavstack::estimation::test
