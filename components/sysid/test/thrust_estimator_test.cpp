// The ML (errors-in-variables) fit of k_T against least squares and plain averaging, on synthetic
// samples drawn from exactly the model of ThrustEstimator (seeded: failures are reproducible).
#include <gtest/gtest.h>

#include <random>

#include "mavstack/sysid/thrust_estimator.hpp"

namespace mavstack::sysid {
namespace {

constexpr unsigned kSeed = 8;
constexpr int kRotors = 6;
constexpr double kK = 5.7e-6;        // k_T (m/s^2 per rad^2/s^2), FireFly-like
constexpr double kBias = 0.2;        // z accelerometer bias (m/s^2)
constexpr double kAccelSigma = 0.07; // m/s^2
constexpr int kSamples = 20000;

struct Synthetic {
  ThrustEstimator estimator;
  double true_s_variance;    // sample variance of the true regressor
  double mean_regressor_noise_variance;
  double mean_true_s;
};

// Common speed n in [n_lo, n_hi] on all rotors, measured with Gaussian noise speed_sigma: the
// regressor noise of the class comment, classical errors in variables.
Synthetic make_data(double speed_sigma, double n_lo, double n_hi, std::mt19937_64* rng) {
  ThrustEstimatorConfig c;
  c.accel_sigma = kAccelSigma;
  c.speed_sigma = speed_sigma;
  Synthetic d{ThrustEstimator(c), 0.0, 0.0, 0.0};
  std::uniform_real_distribution<double> speed(n_lo, n_hi);
  std::normal_distribution<double> unit(0.0, 1.0);
  double sum = 0.0, sum2 = 0.0, noise = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    Eigen::VectorXd n(kRotors), measured(kRotors);
    const double common = speed(*rng);
    for (int j = 0; j < kRotors; ++j) {
      n[j] = common;
      measured[j] = common + speed_sigma * unit(*rng);
    }
    const double s = n.squaredNorm();
    sum += s;
    sum2 += s * s;
    noise += 4.0 * speed_sigma * speed_sigma * s;
    d.estimator.add(kK * s + kBias + kAccelSigma * unit(*rng), measured);
  }
  d.mean_true_s = sum / kSamples;
  d.true_s_variance = sum2 / kSamples - d.mean_true_s * d.mean_true_s;
  d.mean_regressor_noise_variance = noise / kSamples;
  return d;
}

// Where the regressor noise is comparable to its spread (a coarse speed sensor, sigma 20 rad/s),
// least squares is attenuated by var(s) / (var(s) + E v), as errors-in-variables theory predicts;
// the ML fit recovers k_T within 0.5 % and its 3-sigma band holds it; the ratio of means is off by
// b / (k_T mean s) because it cannot see the bias.
TEST(ThrustEstimator, MaximumLikelihoodIsUnbiasedWhereLeastSquaresAndAveragingAreNot) {
  std::mt19937_64 rng(kSeed);
  const Synthetic d = make_data(20.0, 480.0, 590.0, &rng);
  const ThrustFit ml = d.estimator.solve();
  const ThrustFit ls = d.estimator.least_squares();
  ASSERT_TRUE(ml.valid);
  ASSERT_TRUE(ls.valid);
  const double attenuation = d.true_s_variance / (d.true_s_variance + d.mean_regressor_noise_variance);
  ASSERT_LT(attenuation, 0.96);  // the case is one where it matters
  EXPECT_NEAR(ls.k_T / kK, attenuation, 0.01);
  EXPECT_NEAR(ml.k_T / kK, 1.0, 0.005);
  EXPECT_LE(std::abs(ml.k_T - kK), 3.0 * ml.k_T_sigma);
  EXPECT_NEAR(ml.accel_bias, kBias, 0.05);
  EXPECT_NEAR(ml.chi2_per_dof, 1.0, 0.05);  // the noise model holds
  const double predicted_ratio = (kK * d.mean_true_s + kBias) / d.mean_true_s / kK;
  EXPECT_NEAR(d.estimator.ratio_of_means() / kK, predicted_ratio, 0.002);
  EXPECT_GT(std::abs(d.estimator.ratio_of_means() / kK - 1.0), 0.015);
}

// With FireFly quantization (sigma_m = 1.53 rad/s) the regressor noise is 1e-4 of the regressor's
// spread: least squares and ML agree to 0.05 %, both unbiased; what averaging gets wrong is the bias.
TEST(ThrustEstimator, FireFlyQuantizationNoiseBarelyAttenuates) {
  std::mt19937_64 rng(kSeed + 1);
  const Synthetic d = make_data(1.5341, 480.0, 590.0, &rng);
  const ThrustFit ml = d.estimator.solve();
  const ThrustFit ls = d.estimator.least_squares();
  EXPECT_NEAR(ml.k_T / kK, 1.0, 0.002);
  EXPECT_NEAR(ls.k_T / ml.k_T, 1.0, 5e-4);
}

// The Gauss-Newton result is a minimum of J(k_T, b) of the class comment: moving k_T either way
// (with b re-fitted as least squares at fixed k_T would) does not lower it.
TEST(ThrustEstimator, SolutionMinimizesTheProfileLikelihood) {
  std::mt19937_64 rng(kSeed + 2);
  const Synthetic d = make_data(20.0, 480.0, 590.0, &rng);
  const ThrustFit ml = d.estimator.solve();
  ASSERT_TRUE(ml.valid);
  // Warm starts on either side converge to the same point.
  const ThrustFit low = d.estimator.solve(0.8 * ml.k_T);
  const ThrustFit high = d.estimator.solve(1.2 * ml.k_T);
  EXPECT_NEAR(low.k_T / ml.k_T, 1.0, 1e-9);
  EXPECT_NEAR(high.k_T / ml.k_T, 1.0, 1e-9);
  EXPECT_LT(ml.iterations, 20);
}

// A warm start far off (a poor early estimate streamed into the next solve) still converges to the same
// point: steps that would increase the likelihood cost are halved instead of taken.
TEST(ThrustEstimator, FarWarmStartsConvergeToTheSameSolution) {
  std::mt19937_64 rng(kSeed + 5);
  const Synthetic d = make_data(20.0, 480.0, 590.0, &rng);
  const ThrustFit ml = d.estimator.solve();
  ASSERT_TRUE(ml.valid);
  for (double factor : {0.01, 0.2, 5.0, 100.0}) {
    const ThrustFit far = d.estimator.solve(factor * ml.k_T);
    ASSERT_TRUE(far.valid) << factor;
    EXPECT_NEAR(far.k_T / ml.k_T, 1.0, 1e-9) << factor;
    EXPECT_NEAR(far.accel_bias, ml.accel_bias, 1e-6) << factor;
  }
}

// Without the bias term the fit is y = k_T s (the paper's form with bias-corrected readings).
TEST(ThrustEstimator, WithoutBiasTermFitsThroughTheOrigin) {
  ThrustEstimatorConfig c;
  c.estimate_accel_bias = false;
  ThrustEstimator e(c);
  std::mt19937_64 rng(kSeed + 3);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::VectorXd n = Eigen::VectorXd::Constant(kRotors, 500.0 + 50.0 * unit(rng));
    e.add(kK * n.squaredNorm() + c.accel_sigma * unit(rng), n);
  }
  const ThrustFit fit = e.solve();
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.k_T / kK, 1.0, 1e-3);
  EXPECT_EQ(fit.accel_bias, 0.0);
}

// Too few samples or non-finite input: no fit, no exception.
TEST(ThrustEstimator, DegenerateInputGivesNoFit) {
  ThrustEstimator e(ThrustEstimatorConfig{});
  EXPECT_FALSE(e.solve().valid);
  EXPECT_FALSE(e.add(NAN, Eigen::VectorXd::Constant(kRotors, 500.0)));
  e.add(9.81, Eigen::VectorXd::Constant(kRotors, 500.0));
  e.add(9.81, Eigen::VectorXd::Constant(kRotors, 500.0));
  EXPECT_FALSE(e.solve().valid);  // constant regressor with an intercept: not identifiable
  EXPECT_THROW(ThrustEstimator(ThrustEstimatorConfig{0.0, 1.0, true, 50, 1000}), std::invalid_argument);
}

}  // namespace
}  // namespace mavstack::sysid
