#pragma once
// The 2-state EKF of Sec. III-D (Eqs. 20-21) that identifies one rate axis' k. Pure C++/Eigen.
#include <Eigen/Core>

namespace mavstack::sysid {

struct RateAxisEkfConfig {
  double gyro_sigma{3.64e-3};  // per-sample std of the gyro on this axis (rad/s), > 0
  double speed_sigma{1.5341};  // sigma_m of Eq. 19 (rad/s), > 0
  double unmodeled_accel_density{0.05};  // white angular acceleration the model lacks (gyroscopic
                                        // coupling, rotor drag, vibration) (rad/s^2/sqrt(Hz)), >= 0
  double k_random_walk{0.0};   // dk/dt noise density (per sqrt(s)), >= 0; 0: k constant (Eq. 21)
  double initial_k{0.0};       // prior mean of k
  double initial_k_sigma{1e-3};  // prior std of k, > 0 (k ~ 1e-6..1e-4 for n in rad/s)
};

/// x = [w, k] for one body axis with row a = A_row of Eq. 15:
///   dw/dt = k a n~,  n~ = [(n_1 + n_n)^2 ... ]  (Eq. 20),  dk/dt = 0 (Eq. 21),  z = w (gyro).
/// Discretized between samples with the trapezoid of the two measured speed vectors. Process
/// noise on w: (dt k)^2 Var(a n~) with Var((n + n_n)^2) ~ 4 n^2 sigma_m^2 per rotor (the input's
/// quantization noise, Eq. 19, propagated through a), plus unmodeled_accel_density^2 dt.
class RateAxisEkf {
 public:
  /// @throws std::invalid_argument if the row is empty or not finite or a sigma is invalid.
  RateAxisEkf(const Eigen::RowVectorXd& allocation_row, const RateAxisEkfConfig& config);

  /// Starts (or restarts, keeping k and its variance once initialized) at the measured rate.
  void initialize(double w_measured);
  bool initialized() const { return initialized_; }

  /// Propagates over dt_s > 0 with the measured speeds at both ends (rad/s), then fuses the gyro
  /// rate z (rad/s, bias removed). Sizes must equal the row's; asserted.
  void step(double dt_s, const Eigen::Ref<const Eigen::VectorXd>& speeds_begin,
            const Eigen::Ref<const Eigen::VectorXd>& speeds_end, double w_measured);

  double rate() const { return x_[0]; }
  double k() const { return x_[1]; }
  double k_sigma() const;
  const Eigen::Matrix2d& covariance() const { return p_; }
  const Eigen::Vector2d& state() const { return x_; }

 private:
  double input(const Eigen::Ref<const Eigen::VectorXd>& speeds) const;           // a n~
  double input_variance(const Eigen::Ref<const Eigen::VectorXd>& speeds) const;  // Var(a n~)

  Eigen::RowVectorXd a_;
  RateAxisEkfConfig config_;
  bool initialized_{false};
  bool k_initialized_{false};
  Eigen::Vector2d x_{Eigen::Vector2d::Zero()};
  Eigen::Matrix2d p_{Eigen::Matrix2d::Zero()};
};

}  // namespace mavstack::sysid
