#pragma once
// Identification of k = [k_wx k_wy k_wz k_T] (Sec. III-D, Eq. 18) from paired IMU and measured
// rotor-speed samples: one loop over samples serves the live component and offline recordings.
// Pure C++/Eigen.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "mavstack/sysid/rate_axis_ekf.hpp"
#include "mavstack/sysid/thrust_estimator.hpp"

namespace mavstack::sysid {

inline constexpr int kMaxRotors = 8;
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;  // no heap

/// Estimator options; every key of the `options` map in deploy/sysid/sysid.yaml.
struct SysidOptions {
  double rest_duration_s{1.0};      // first seconds of data: vehicle at rest (w = 0), gyro bias =
                                    // mean gyro there; no estimation before (s), >= 0
  double gyro_noise_sigma{3.64e-3};   // per-sample gyro std (rad/s), > 0: ADIS16448 density x sqrt(1 kHz)
  double accel_noise_sigma{0.0713};   // per-sample accelerometer std (m/s^2), > 0: likewise
  bool estimate_accel_bias{true};     // z accelerometer bias fitted with k_T (needs thrust variation)
  double min_rotor_speed_rad_s{150.0};  // samples with a rotor slower than this are skipped (on the
                                        // ground at idle the IMU does not see the rotors) (rad/s), >= 0
  double unmodeled_accel_density{0.05};  // see RateAxisEkfConfig (rad/s^2/sqrt(Hz)), >= 0
  Eigen::Vector3d initial_k_w{Eigen::Vector3d::Zero()};           // EKF prior mean, roll pitch yaw
  Eigen::Vector3d initial_k_w_sigma{Eigen::Vector3d::Constant(1e-3)};  // EKF prior std, each > 0
  double max_gap_s{0.05};           // a larger step between samples restarts the rate EKFs' w (s), > 0
  double trace_period_s{0.1};       // history of estimates for convergence times and plots (s), > 0
  double convergence_tolerance{0.01};  // relative band around the final value (see Estimate), (0, 1)
};

/// One paired sample: IMU reading and the rotor speeds measured at (about) the same time.
struct SysidSample {
  std::uint64_t stamp_ns{0};
  Eigen::Vector3d w_B{Eigen::Vector3d::Zero()};  // gyro, raw (rad/s), B
  Eigen::Vector3d f_B{Eigen::Vector3d::Zero()};  // accelerometer, raw specific force (m/s^2), B
  RotorVector speeds_rad_s;                      // measured (quantized) rotor speeds, one per rotor
};

/// One parameter of k with its std and convergence time.
struct Estimate {
  double value{std::numeric_limits<double>::quiet_NaN()};
  double sigma{std::numeric_limits<double>::quiet_NaN()};
  /// Seconds from the first estimation sample (after the rest period) to the first trace point
  /// after which every estimate, this one included, stays within +-convergence_tolerance of
  /// `value`; NaN while the last trace point is outside that band or there is no trace.
  double convergence_time_s{std::numeric_limits<double>::quiet_NaN()};
  bool valid{false};
};

struct SysidResult {
  std::array<Estimate, 4> k;            // k_wx, k_wy, k_wz, k_T (Eq. 18), n in rad/s
  Eigen::Vector3d gyro_bias_B{Eigen::Vector3d::Zero()};  // from the rest period (rad/s)
  double accel_bias_z{0.0};             // fitted with k_T (m/s^2)
  double accel_bias_z_sigma{std::numeric_limits<double>::quiet_NaN()};
  double thrust_chi2_per_dof{std::numeric_limits<double>::quiet_NaN()};
  std::uint64_t samples_used{0};        // samples that reached the estimators
  std::uint64_t samples_skipped{0};     // slow rotors, wrong rotor count, non-finite
  double estimation_duration_s{0.0};    // from the first to the last estimation sample
};

/// A point of the estimates' history (every trace_period_s).
struct TracePoint {
  double t_s;             // since the first estimation sample
  Eigen::Vector4d k;      // k_wx, k_wy, k_wz, k_T
  Eigen::Vector4d sigma;
};

/// Gyro bias from the rest period, then per sample: the three RateAxisEkf (Eqs. 20-21) on the rows
/// roll, pitch, yaw of A and the ThrustEstimator on A_4 n and f_z. The samples must be in stamp order.
class SysidEstimator {
 public:
  /// A: allocation matrix of Eq. 15 (4 x rotors); speed_sigma: sigma_m of Eq. 19 (rad/s).
  /// @throws std::invalid_argument if A is not 4 x 1..8 and finite or an option is invalid.
  SysidEstimator(const Eigen::Matrix<double, 4, Eigen::Dynamic>& allocation_matrix, double speed_sigma,
                 const SysidOptions& options);

  /// Never throws; a sample out of order, with the wrong rotor count or non-finite is skipped.
  void add(const SysidSample& sample);

  /// Current estimates (solves the k_T fit; O(samples)).
  SysidResult result() const;
  const std::vector<TracePoint>& trace() const { return trace_; }
  bool estimating() const { return estimating_; }  // rest period over

  /// The plain averaging estimators of k_T on the same samples (for comparison).
  double thrust_ratio_of_means() const { return thrust_.ratio_of_means(); }
  double thrust_mean_of_ratios() const { return thrust_.mean_of_ratios(); }

 private:
  void push_trace(double t_s);

  Eigen::Matrix<double, 4, Eigen::Dynamic> a_;
  SysidOptions options_;
  std::array<RateAxisEkf, 3> rate_ekfs_;
  ThrustEstimator thrust_;

  bool have_first_{false};
  std::uint64_t first_ns_{0};
  std::uint64_t last_ns_{0};
  Eigen::Vector3d gyro_sum_{Eigen::Vector3d::Zero()};
  std::uint64_t rest_samples_{0};
  bool estimating_{false};
  std::uint64_t start_ns_{0};
  Eigen::Vector3d gyro_bias_{Eigen::Vector3d::Zero()};
  bool have_previous_{false};     // previous used sample, for the EKF prediction
  std::uint64_t previous_ns_{0};
  RotorVector previous_speeds_;
  std::uint64_t used_{0}, skipped_{0};
  double last_trace_s_{-1.0};
  double last_k_T_{0.0};          // warm start of the trace fits
  std::vector<TracePoint> trace_;
};

/// Convergence time of `values` (sampled at `times`) towards `final_value`: the first time after
/// which every value lies within +-tolerance |final_value|; NaN if the last one does not.
double convergence_time(const std::vector<double>& times, const std::vector<double>& values,
                        double final_value, double tolerance);

/// Pairs the two streams for SysidEstimator: each IMU sample with the latest rotor speeds, if they
/// are at most max_age_ns older (or newer: same-stamp samples may arrive in either order).
class SamplePairer {
 public:
  explicit SamplePairer(std::uint64_t max_age_ns) : max_age_ns_(max_age_ns) {}
  void add_rotor_speeds(std::uint64_t stamp_ns, const RotorVector& speeds_rad_s);
  std::optional<SysidSample> add_imu(std::uint64_t stamp_ns, const Eigen::Vector3d& w_B,
                                     const Eigen::Vector3d& f_B) const;

 private:
  std::uint64_t max_age_ns_;
  bool have_speeds_{false};
  std::uint64_t speeds_ns_{0};
  RotorVector speeds_;
};

}  // namespace mavstack::sysid
