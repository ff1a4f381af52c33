#pragma once
// Maximum-likelihood estimate of k_T (Sec. III-D, Eq. 18 row 4): body-z specific force against the
// sum of squared measured rotor speeds, both noisy (errors in variables, Engel et al. IROS 2012).
// Pure C++/Eigen.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <vector>

namespace mavstack::sysid {

/// Noise model of the k_T fit.
struct ThrustEstimatorConfig {
  double accel_sigma{0.0713};    // per-sample std of the accelerometer's z reading (m/s^2), > 0
  double speed_sigma{1.5341};    // sigma_m of Eq. 19, quantization std of each rotor speed (rad/s), > 0
  bool estimate_accel_bias{true};  // fit y = k_T s + b (b: z accelerometer bias) instead of y = k_T s
  int max_iterations{50};        // Gauss-Newton iterations, > 0
  int block_samples{1000};       // consecutive samples per block of the sandwich covariance, > 0
};

/// One fit. k_T in m/s^2 per rad^2/s^2 (n in rad/s).
struct ThrustFit {
  bool valid{false};         // enough samples, regressor not degenerate, iterations converged
  double k_T{std::numeric_limits<double>::quiet_NaN()};
  double k_T_sigma{std::numeric_limits<double>::quiet_NaN()};
  double accel_bias{0.0};    // b (m/s^2); 0 when not estimated
  double accel_bias_sigma{std::numeric_limits<double>::quiet_NaN()};
  double chi2_per_dof{std::numeric_limits<double>::quiet_NaN()};  // ~1 when the noise model holds
  int iterations{0};
  std::size_t samples{0};
};

/// Errors-in-variables ML estimator of k_T. Per sample i:
///   y_i  = k_T s_i + b + e_i,       e_i ~ N(0, accel_sigma^2)          (accelerometer)
///   s~_i = s_i + d_i,               d_i ~ N(0, v_i), v_i = 4 sigma_m^2 sum_j n~_ij^2
/// where s_i = A_4 n_i = sum_j n_ij^2 is the true regressor (Eq. 18) and s~_i the one built from the
/// quantized speeds n~ (Eq. 19; (n + n_n)^2 - n^2 ~ 2 n n_n). The joint likelihood over (k_T, b,
/// s_1..s_N) is maximized over the unknown true s_i in closed form, leaving
///   J(k_T, b) = sum_i (y_i - k_T s~_i - b)^2 / (accel_sigma^2 + k_T^2 v_i),
/// which is minimized by Gauss-Newton on the normalized residuals, started from least squares.
/// With constant v and b = 0 its minimizer is the closed form of Engel et al.; here v_i varies with
/// the speeds and b is the accelerometer bias, so it is iterated. Covariance: the larger of
/// (J^T J)^-1 of the normalized residuals scaled by max(1, chi^2/dof) and the block sandwich
/// H^-1 (sum_b g_b g_b^T) H^-1 (g_b: gradient over a block of consecutive samples), because the
/// residuals are not white in flight (body drag ~ v_z, accelerometer bias drift): over a short
/// window they correlate with the thrust excitation, which white-noise theory calls impossible.
/// Stores the samples (3 doubles each): a fit can be recomputed as often as needed.
class ThrustEstimator {
 public:
  /// @throws std::invalid_argument if a sigma is not finite and > 0 or max_iterations < 1.
  explicit ThrustEstimator(const ThrustEstimatorConfig& config);

  /// f_z: accelerometer z reading (m/s^2, B); speeds: measured rotor speeds (rad/s). Non-finite
  /// input is ignored (returns false).
  bool add(double f_z, const Eigen::Ref<const Eigen::VectorXd>& speeds_rad_s);

  /// The ML fit; k_start (if > 0) warm-starts it, else least squares does.
  ThrustFit solve(double k_start = 0.0) const;

  /// The estimators the paper warns against, for comparison (no bias handling, no noise model):
  double ratio_of_means() const;  // sum y / sum s~
  double mean_of_ratios() const;  // mean of y_i / s~_i
  /// Ordinary least squares of y on s~ (with intercept if estimate_accel_bias): ignores d_i.
  ThrustFit least_squares() const;

  std::size_t size() const { return samples_.size(); }
  void clear() { samples_.clear(); }

 private:
  struct Sample {
    double y;      // f_z (m/s^2)
    double s;      // s~ = sum n~^2 (rad^2/s^2)
    double var_s;  // v (rad^4/s^4)
  };
  ThrustEstimatorConfig config_;
  std::vector<Sample> samples_;
};

}  // namespace mavstack::sysid
