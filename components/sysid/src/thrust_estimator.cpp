#include "mavstack/sysid/thrust_estimator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mavstack::sysid {
namespace {
bool positive(double x) { return std::isfinite(x) && x > 0.0; }
}  // namespace

ThrustEstimator::ThrustEstimator(const ThrustEstimatorConfig& config) : config_(config) {
  if (!positive(config.accel_sigma) || !positive(config.speed_sigma) || config.max_iterations < 1 ||
      config.block_samples < 1) {
    throw std::invalid_argument("ThrustEstimator: sigmas must be finite and > 0, max_iterations, block_samples >= 1");
  }
}

bool ThrustEstimator::add(double f_z, const Eigen::Ref<const Eigen::VectorXd>& speeds_rad_s) {
  if (!std::isfinite(f_z) || !speeds_rad_s.allFinite() || speeds_rad_s.size() == 0) {
    return false;
  }
  const double s = speeds_rad_s.squaredNorm();  // A_4 n~: the thrust row of A is all ones
  // (n + n_n)^2 - n^2 = 2 n n_n + n_n^2: variance 4 n^2 sigma_m^2 per rotor (Eq. 19); the
  // n_n^2 term is 1e-5 of it at hover speeds and left out.
  const double var_s = 4.0 * config_.speed_sigma * config_.speed_sigma * s;
  samples_.push_back({f_z, s, var_s});
  return true;
}

double ThrustEstimator::ratio_of_means() const {
  double sy = 0.0, ss = 0.0;
  for (const Sample& p : samples_) {
    sy += p.y;
    ss += p.s;
  }
  return samples_.empty() || ss <= 0.0 ? std::nan("") : sy / ss;
}

double ThrustEstimator::mean_of_ratios() const {
  double sum = 0.0;
  std::size_t count = 0;
  for (const Sample& p : samples_) {
    if (p.s > 0.0) {
      sum += p.y / p.s;
      ++count;
    }
  }
  return count == 0 ? std::nan("") : sum / static_cast<double>(count);
}

ThrustFit ThrustEstimator::least_squares() const {
  ThrustFit fit;
  fit.samples = samples_.size();
  const int params = config_.estimate_accel_bias ? 2 : 1;
  if (samples_.size() < static_cast<std::size_t>(params) + 1) {
    return fit;
  }
  // Regressor scaled by its mean: the unknowns become order-1 numbers (k s0 ~ g).
  double s0 = 0.0;
  for (const Sample& p : samples_) s0 += p.s;
  s0 /= static_cast<double>(samples_.size());
  if (!(s0 > 0.0)) return fit;
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  for (const Sample& p : samples_) {
    const Eigen::Vector2d j(p.s / s0, 1.0);
    h += j * j.transpose();
    g += j * p.y;
  }
  double chi2 = 0.0;
  Eigen::Vector2d theta(0.0, 0.0);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  if (params == 2) {
    if (std::abs(h.determinant()) <= 1e-12 * h(0, 0) * h(1, 1)) return fit;
    theta = h.ldlt().solve(g);
    cov = h.inverse();
  } else {
    theta[0] = g[0] / h(0, 0);
    cov(0, 0) = 1.0 / h(0, 0);
  }
  for (const Sample& p : samples_) {
    const double r = p.y - theta[0] * p.s / s0 - theta[1];
    chi2 += r * r;
  }
  const double dof = static_cast<double>(samples_.size()) - params;
  const double sigma2 = chi2 / dof;  // OLS: noise level from the residuals
  fit.valid = true;
  fit.k_T = theta[0] / s0;
  fit.k_T_sigma = std::sqrt(sigma2 * cov(0, 0)) / s0;
  fit.accel_bias = theta[1];
  fit.accel_bias_sigma = params == 2 ? std::sqrt(sigma2 * cov(1, 1)) : std::nan("");
  fit.chi2_per_dof = sigma2 / (config_.accel_sigma * config_.accel_sigma);
  return fit;
}

ThrustFit ThrustEstimator::solve(double k_start) const {
  ThrustFit fit = least_squares();
  if (!fit.valid) {
    return fit;
  }
  const bool bias = config_.estimate_accel_bias;
  const int params = bias ? 2 : 1;
  double s0 = 0.0;
  for (const Sample& p : samples_) s0 += p.s;
  s0 /= static_cast<double>(samples_.size());
  // theta = [kappa, b], kappa = k_T s0; start from the warm start or least squares.
  Eigen::Vector2d theta(k_start > 0.0 ? k_start * s0 : fit.k_T * s0, bias ? fit.accel_bias : 0.0);
  const double var_y = config_.accel_sigma * config_.accel_sigma;
  const double s0_squared = s0 * s0;

  Eigen::Matrix2d jtj = Eigen::Matrix2d::Identity();
  double chi2 = 0.0;
  bool converged = false;
  int iteration = 0;
  // Gauss-Newton on e_i = r_i / sqrt(D_i), r_i = y_i - kappa x_i - b, D_i = var_y + kappa^2 v_i
  // (x_i, v_i: s~_i and v_i in units of s0): J(k_T, b) = sum e_i^2 of the class comment.
  // Residual e_i and its gradient j_i; de/dkappa includes the kappa-dependence of D_i (the regressor
  // noise enters through k_T).
  const auto residual = [&](const Sample& p, const Eigen::Vector2d& at, Eigen::Vector2d* j) {
    const double x = p.s / s0;
    const double v = p.var_s / s0_squared;
    const double d = var_y + at[0] * at[0] * v;
    const double inv_sqrt_d = 1.0 / std::sqrt(d);
    const double r = p.y - at[0] * x - at[1];
    *j = Eigen::Vector2d(-x * inv_sqrt_d - r * at[0] * v * inv_sqrt_d / d, bias ? -inv_sqrt_d : 0.0);
    return r * inv_sqrt_d;
  };
  const auto cost = [&](const Eigen::Vector2d& at) {
    double sum = 0.0;
    Eigen::Vector2d j;
    for (const Sample& p : samples_) sum += std::pow(residual(p, at, &j), 2);
    return sum;
  };
  for (iteration = 1; iteration <= config_.max_iterations; ++iteration) {
    jtj.setZero();
    Eigen::Vector2d jte = Eigen::Vector2d::Zero();
    chi2 = 0.0;
    for (const Sample& p : samples_) {
      Eigen::Vector2d j;
      const double e = residual(p, theta, &j);
      jtj += j * j.transpose();
      jte += j * e;
      chi2 += e * e;
    }
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    if (bias) {
      step = -jtj.ldlt().solve(jte);
    } else {
      step[0] = -jte[0] / jtj(0, 0);
      jtj(1, 1) = 1.0;  // keeps the inverse below defined; b is not a parameter
    }
    if (!step.allFinite()) {
      return ThrustFit{};
    }
    // D_i depends on kappa, so a full Gauss-Newton step can overshoot (from a poor warm start it can run
    // away): halve it until J does not grow and kappa stays positive.
    Eigen::Vector2d trial = theta + step;
    for (int halving = 0; halving < 40 && !(trial[0] > 0.0 && cost(trial) <= chi2); ++halving) {
      step *= 0.5;
      trial = theta + step;
    }
    theta = trial;
    if (std::abs(step[0]) <= 1e-12 * std::abs(theta[0]) && std::abs(step[1]) <= 1e-12) {
      converged = true;
      break;
    }
  }
  const double dof = static_cast<double>(samples_.size()) - params;
  Eigen::Matrix2d cov = jtj.inverse() * std::max(1.0, chi2 / dof);
  // Block sandwich at the solution (see the class comment).
  Eigen::Matrix2d meat = Eigen::Matrix2d::Zero();
  Eigen::Vector2d block = Eigen::Vector2d::Zero();
  std::size_t in_block = 0;
  for (const Sample& p : samples_) {
    Eigen::Vector2d j;
    const double e = residual(p, theta, &j);
    block += j * e;
    if (++in_block == static_cast<std::size_t>(config_.block_samples)) {
      meat += block * block.transpose();
      block.setZero();
      in_block = 0;
    }
  }
  meat += block * block.transpose();
  const Eigen::Matrix2d h_inverse = jtj.inverse();
  const Eigen::Matrix2d sandwich = h_inverse * meat * h_inverse;
  for (int i = 0; i < params; ++i) {
    if (sandwich(i, i) > cov(i, i)) {
      cov(i, i) = sandwich(i, i);
    }
  }
  ThrustFit ml;
  ml.valid = converged && theta[0] > 0.0;
  ml.k_T = theta[0] / s0;
  ml.k_T_sigma = std::sqrt(cov(0, 0)) / s0;
  ml.accel_bias = bias ? theta[1] : 0.0;
  ml.accel_bias_sigma = bias ? std::sqrt(cov(1, 1)) : std::nan("");
  ml.chi2_per_dof = chi2 / dof;
  ml.iterations = iteration;
  ml.samples = samples_.size();
  return ml;
}

}  // namespace mavstack::sysid
