#include "mavstack/sysid/rate_axis_ekf.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>

namespace mavstack::sysid {

RateAxisEkf::RateAxisEkf(const Eigen::RowVectorXd& allocation_row, const RateAxisEkfConfig& config)
    : a_(allocation_row), config_(config) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (a_.size() == 0 || !a_.allFinite()) {
    throw std::invalid_argument("RateAxisEkf: allocation row must be non-empty and finite");
  }
  if (!positive(config.gyro_sigma) || !positive(config.speed_sigma) || !positive(config.initial_k_sigma) ||
      !non_negative(config.unmodeled_accel_density) || !non_negative(config.k_random_walk) ||
      !std::isfinite(config.initial_k)) {
    throw std::invalid_argument("RateAxisEkf: sigmas must be finite and > 0 (densities >= 0)");
  }
}

double RateAxisEkf::input(const Eigen::Ref<const Eigen::VectorXd>& speeds) const {
  return a_.dot(speeds.cwiseAbs2());  // A_row n~ (Eq. 20)
}

double RateAxisEkf::input_variance(const Eigen::Ref<const Eigen::VectorXd>& speeds) const {
  // Var(a . (n + n_n)^2) = sum a_j^2 4 n_j^2 sigma_m^2 (first order in n_n, Eq. 19).
  const double s2 = config_.speed_sigma * config_.speed_sigma;
  return 4.0 * s2 * a_.cwiseAbs2().dot(speeds.cwiseAbs2());
}

double RateAxisEkf::k_sigma() const { return std::sqrt(std::max(0.0, p_(1, 1))); }

void RateAxisEkf::initialize(double w_measured) {
  const double r = config_.gyro_sigma * config_.gyro_sigma;
  x_[0] = w_measured;
  p_(0, 0) = r;
  p_(0, 1) = p_(1, 0) = 0.0;
  if (!k_initialized_) {
    x_[1] = config_.initial_k;
    p_(1, 1) = config_.initial_k_sigma * config_.initial_k_sigma;
    k_initialized_ = true;
  }
  initialized_ = true;
}

void RateAxisEkf::step(double dt_s, const Eigen::Ref<const Eigen::VectorXd>& speeds_begin,
                       const Eigen::Ref<const Eigen::VectorXd>& speeds_end, double w_measured) {
  assert(speeds_begin.size() == a_.size() && speeds_end.size() == a_.size());
  assert(initialized_ && dt_s > 0.0);
  // Prediction, trapezoid over the step: w+ = w + dt k u, u = (u_begin + u_end) / 2 (Eq. 20).
  const double u = 0.5 * (input(speeds_begin) + input(speeds_end));
  const double var_u = 0.25 * (input_variance(speeds_begin) + input_variance(speeds_end));
  Eigen::Matrix2d f;
  f << 1.0, dt_s * u, 0.0, 1.0;
  x_[0] += dt_s * x_[1] * u;
  Eigen::Matrix2d q = Eigen::Matrix2d::Zero();
  // Input noise enters through the current k (the EKF's linearization of the product k u).
  q(0, 0) = dt_s * dt_s * x_[1] * x_[1] * var_u +
            config_.unmodeled_accel_density * config_.unmodeled_accel_density * dt_s;
  q(1, 1) = config_.k_random_walk * config_.k_random_walk * dt_s;
  p_ = f * p_ * f.transpose() + q;

  // Update with z = w (gyro), H = [1 0]; Joseph form keeps P symmetric positive semi-definite.
  const double r = config_.gyro_sigma * config_.gyro_sigma;
  const double s = p_(0, 0) + r;
  const Eigen::Vector2d gain = p_.col(0) / s;
  x_ += gain * (w_measured - x_[0]);
  Eigen::Matrix2d i_kh = Eigen::Matrix2d::Identity();
  i_kh.col(0) -= gain;
  p_ = i_kh * p_ * i_kh.transpose() + gain * r * gain.transpose();
  p_ = 0.5 * (p_ + p_.transpose());
}

}  // namespace mavstack::sysid
