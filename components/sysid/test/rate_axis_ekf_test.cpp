// The 2-state EKF of Eqs. 20-21 on one synthetic axis: exact dynamics dw/dt = k a n^2, gyro noise,
// rotor speeds quantized as on the FireFly (Eq. 19). Seeded.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "mavstack/sysid/rate_axis_ekf.hpp"
#include "mavstack/sysid/sysid_estimator.hpp"

namespace mavstack::sysid {
namespace {

constexpr unsigned kSeed = 20;
constexpr double kPi = 3.14159265358979323846;
constexpr double kK = 5.3e-5;                           // k_wx of the FireFly (Eq. 18)
constexpr double kUnit = 50.75 / 60.0 * 2.0 * kPi;      // c_m (Eq. 19)
constexpr double kSigmaM = kUnit / 3.4641016151377544;  // c_m / sqrt(12)
constexpr double kDt = 1e-3;

Eigen::RowVectorXd roll_row() {
  Eigen::RowVectorXd a(6);
  a << 0.5, 1.0, 0.5, -0.5, -1.0, -0.5;  // Eq. 15
  return a;
}

Eigen::VectorXd quantized(const Eigen::VectorXd& n) { return (n / kUnit).array().round().matrix() * kUnit; }

// A 1 Hz roll excitation of ~2 rad/s: after 5 s k is within 0.5 % and inside its 3-sigma band,
// and the covariance stays symmetric positive definite throughout.
TEST(RateAxisEkf, IdentifiesKFromQuantizedSpeedsAndNoisyGyro) {
  RateAxisEkfConfig c;
  c.speed_sigma = kSigmaM;
  RateAxisEkf ekf(roll_row(), c);
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const Eigen::RowVectorXd a = roll_row();
  const double n_hover = 535.0;
  // Differential speeds giving w_dot = 2 (2 pi f) cos(2 pi f t): w = 2 sin(2 pi f t).
  const auto speeds = [&](double t) {
    const double w_dot = 2.0 * 2.0 * kPi * std::cos(2.0 * kPi * t);
    const double delta = w_dot / (kK * a.squaredNorm());  // n^2 = n_h^2 + delta a^T
    return Eigen::VectorXd((Eigen::VectorXd::Constant(6, n_hover * n_hover) + delta * a.transpose()).cwiseSqrt());
  };
  double w = 0.0;
  ekf.initialize(w + c.gyro_sigma * unit(rng));
  Eigen::VectorXd previous = quantized(speeds(0.0));
  for (int i = 1; i <= 5000; ++i) {
    const double t = i * kDt;
    // Exact integral of dw/dt = k a n(t)^2 over the step (trapezoid is exact enough at 1 kHz for
    // the truth; midpoint check of the filter's own discretization).
    w += kDt * kK * 0.5 * (a.dot(speeds(t - kDt).cwiseAbs2()) + a.dot(speeds(t).cwiseAbs2()));
    const Eigen::VectorXd measured = quantized(speeds(t));
    ekf.step(kDt, previous, measured, w + c.gyro_sigma * unit(rng));
    previous = measured;
    const Eigen::Matrix2d& p = ekf.covariance();
    ASSERT_NEAR(p(0, 1), p(1, 0), 1e-18);
    ASSERT_GT(p.determinant(), 0.0);
    ASSERT_GT(p(0, 0), 0.0);
  }
  EXPECT_NEAR(ekf.k() / kK, 1.0, 0.005);
  EXPECT_LE(std::abs(ekf.k() - kK), 3.0 * ekf.k_sigma());
}

// Without excitation (hover, a n^2 = 0) k is not observable: it stays at its prior.
TEST(RateAxisEkf, NoExcitationLeavesThePrior) {
  RateAxisEkfConfig c;
  c.initial_k = 1e-5;
  c.initial_k_sigma = 1e-4;
  RateAxisEkf ekf(roll_row(), c);
  const Eigen::VectorXd hover = Eigen::VectorXd::Constant(6, 535.0);
  ekf.initialize(0.0);
  for (int i = 0; i < 1000; ++i) ekf.step(kDt, hover, hover, 0.0);
  EXPECT_DOUBLE_EQ(ekf.k(), 1e-5);
  EXPECT_NEAR(ekf.k_sigma(), 1e-4, 1e-12);
}

TEST(RateAxisEkf, RejectsInvalidConfig) {
  RateAxisEkfConfig c;
  c.gyro_sigma = 0.0;
  EXPECT_THROW(RateAxisEkf(roll_row(), c), std::invalid_argument);
  EXPECT_THROW(RateAxisEkf(Eigen::RowVectorXd(), RateAxisEkfConfig{}), std::invalid_argument);
}

// Convergence time: the first time after which every value stays in the band of the final value.
TEST(ConvergenceTime, FirstTimeAfterWhichTheValueStaysInTheBand) {
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(convergence_time(t, {0.0, 1.0, 0.5, 0.995, 1.0}, 1.0, 0.01), 3.0);
  EXPECT_DOUBLE_EQ(convergence_time(t, {1.0, 1.0, 1.0, 1.0, 1.0}, 1.0, 0.01), 0.0);
  EXPECT_TRUE(std::isnan(convergence_time(t, {1.0, 1.0, 1.0, 1.0, 0.5}, 1.0, 0.01)));
}

// Pairing: an IMU sample takes the latest rotor speeds if they are close enough in time.
TEST(SamplePairer, PairsOnlyRecentSpeeds) {
  SamplePairer pairer(2000000);
  EXPECT_FALSE(pairer.add_imu(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).has_value());
  pairer.add_rotor_speeds(10000000, RotorVector::Constant(6, 500.0));
  const auto s = pairer.add_imu(11000000, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->speeds_rad_s.size(), 6);
  EXPECT_FALSE(pairer.add_imu(13000001, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).has_value());
}

}  // namespace
}  // namespace mavstack::sysid
