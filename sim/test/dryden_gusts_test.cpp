#include "mavstack/sim/dryden_gusts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mavstack::sim {
namespace {

constexpr double kDt = 1e-3;        // s
constexpr double kAirspeed = 10.0;  // m/s
constexpr int kSteps = 1000000;     // 1000 s
constexpr std::uint64_t kSeed = 5;

// The discretized shaping filter is stationary with std sigma and autocorrelation
// exp(-V |tau| / L). With correlation time L / V = 0.1 s, 1000 s hold ~5000 independent
// stretches: the std is known to ~1% (checked to 5%), correlations to ~0.02 (checked to 0.05).
TEST(DrydenGusts, StationaryStdAndCorrelationTimeMatchModel) {
  const Eigen::Vector3d sigma(1.5, 1.0, 0.5);
  const Eigen::Vector3d length(1.0, 1.0, 0.5);  // m
  DrydenGusts gusts(sigma, length, kAirspeed, kDt, kSeed);
  std::vector<Eigen::Vector3d> g(kSteps);
  for (int k = 0; k < kSteps; ++k) {
    g[static_cast<std::size_t>(k)] = gusts.update();
  }
  for (int axis = 0; axis < 3; ++axis) {
    const int lag = static_cast<int>(std::lround(length[axis] / kAirspeed / kDt));  // tau = L / V
    double sum_sq = 0.0, sum_lag1 = 0.0, sum_lag = 0.0;
    for (int k = 0; k + lag < kSteps; ++k) {
      const double x = g[static_cast<std::size_t>(k)][axis];
      sum_sq += x * x;
      sum_lag1 += x * g[static_cast<std::size_t>(k + 1)][axis];
      sum_lag += x * g[static_cast<std::size_t>(k + lag)][axis];
    }
    const double variance = sum_sq / (kSteps - lag);
    EXPECT_NEAR(std::sqrt(variance) / sigma[axis], 1.0, 0.05) << "axis " << axis;
    EXPECT_NEAR(sum_lag1 / sum_sq, std::exp(-kAirspeed * kDt / length[axis]), 1e-3)
        << "axis " << axis;
    EXPECT_NEAR(sum_lag / sum_sq, std::exp(-1.0), 0.05) << "axis " << axis;
  }
}

// Zero intensity: no gusts at all.
TEST(DrydenGusts, ZeroSigmaGivesCalmAir) {
  DrydenGusts gusts(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), kAirspeed, kDt, kSeed);
  for (int k = 0; k < 1000; ++k) {
    EXPECT_EQ(gusts.update(), Eigen::Vector3d::Zero());
  }
}

}  // namespace
}  // namespace mavstack::sim
