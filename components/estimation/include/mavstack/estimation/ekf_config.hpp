#pragma once
// Configuration of the pose + IMU error-state EKF: a plain struct with defaults and units, and
// its strict loader. Every key is documented once in deploy/estimation/ekf.yaml.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config

namespace mavstack::estimation {

/// Continuous-time IMU noise (Sec. II-A). Defaults: the ADIS16448-like IMU of the simulator
/// (deploy/sim/default.yaml), so the filter is consistent with the plant's sensors.
struct ImuNoiseConfig {
  double gyro_noise_density{1.1519e-4};   // rad/s/sqrt(Hz), >= 0
  double gyro_random_walk{3.8785e-5};     // gyro bias random walk, rad/s^2/sqrt(Hz), >= 0
  double accel_noise_density{2.2556e-3};  // m/s^2/sqrt(Hz), >= 0
  double accel_random_walk{6.0e-3};       // accel bias random walk, m/s^3/sqrt(Hz), >= 0
};

/// Pose sensor (Sec. V: motion capture at 20 Hz, sigma 1 cm). Used when a pose carries no
/// covariance of its own.
struct PoseNoiseConfig {
  double position_sigma_m{0.01};      // per W axis, > 0
  double attitude_sigma_rad{0.0087266};  // 0.5 deg per axis of a small rotation in the sensor frame, > 0
};

/// Initialization from the first poses and the stationary gyro-bias estimate.
struct InitConfig {
  double duration_s{0.5};              // poses/IMU collected before the first estimate (s), >= 0
  int min_poses{2};                    // at least this many poses, >= 1
  bool velocity_from_poses{false};     // false: v = 0; true: difference of the last two poses
  double velocity_sigma_m_s{0.1};      // initial velocity std per axis (m/s), > 0
  double gyro_bias_sigma_rad_s{0.01};  // prior gyro-bias std when not at rest (rad/s), > 0
  double accel_bias_sigma_m_s2{0.1};   // prior accel-bias std (m/s^2), > 0
  // At rest: std of every gyro axis and |mean f_B| - g within these, pose spread below this.
  double stationary_gyro_std_rad_s{0.02};  // (rad/s), > 0
  double stationary_accel_tol_m_s2{0.3};   // (m/s^2), > 0
  double stationary_position_tol_m{0.05};  // (m), > 0
};

/// Optional online calibration of the pose sensor (the paper's framework, Sec. II-A): scale
/// lambda (z_p = lambda * p_sensor) and the IMU-to-sensor transform (p_BS, q_BS). Off by default:
/// enabling it extends the error state from 15 to 22 dimensions.
struct CalibrationConfig {
  bool enabled{false};
  double initial_scale{1.0};                                   // lambda_0, > 0
  double scale_sigma{0.1};                                     // prior std of lambda, > 0
  Eigen::Vector3d initial_p_BS{Eigen::Vector3d::Zero()};       // sensor origin in B (m)
  double p_BS_sigma_m{0.1};                                    // prior std per axis (m), > 0
  Eigen::Vector3d initial_rpy_BS_deg{Eigen::Vector3d::Zero()};  // R_BS = Rz(y) Ry(p) Rx(r) (deg)
  double attitude_BS_sigma_rad{0.1};                           // prior std per axis (rad), > 0
};

struct EkfConfig {
  double gravity_m_s2{9.81};  // g along -z_W, > 0
  ImuNoiseConfig imu;
  PoseNoiseConfig pose;
  InitConfig init;
  CalibrationConfig calibration;
  // Delayed poses: IMU steps (states + covariances) kept for re-propagation. 0.25 s at 1 kHz
  // covers the 30-100 ms latencies of vision or a ground link with margin.
  double buffer_duration_s{0.25};  // (s), > 0
  double imu_rate_hz{1000.0};      // nominal, sizes the buffer only (Hz), > 0
  double max_imu_gap_s{0.02};      // a longer step is counted as a gap (s), > 0
  double future_tolerance_s{0.01};  // a pose up to this far ahead of the IMU waits (s), >= 0
  double gate_chi2{22.46};          // Mahalanobis gate on the 6-dof pose residual: chi2(6) 99.9%
  int max_consecutive_rejections{20};  // then re-initialize from the poses (1 s at 20 Hz), >= 1
  double pose_timeout_s{0.2};          // no accepted pose this long: degraded (s), > 0
};

/// Strict loader: unknown keys are errors; every key optional with the defaults above. `also_known`:
/// keys of the layer around the filter (the estimator node's) that may sit beside the filter's.
/// @throws config::ConfigError naming file, line and key path.
EkfConfig load_ekf_config(const config::ConfigNode& node, const std::vector<std::string_view>& also_known = {});

/// Loads `path` and reads its root with load_ekf_config. @throws config::ConfigError.
EkfConfig load_ekf_file(const std::string& path);

}  // namespace mavstack::estimation
