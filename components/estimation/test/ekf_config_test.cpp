// The EKF config loader: shipped file = defaults, every key read, errors name key path and line.
#include <gtest/gtest.h>

#include <string>

#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/config/config_test_support.hpp"
#include "mavstack/estimation/ekf.hpp"
#include "mavstack/estimation/ekf_config.hpp"

namespace mavstack::estimation {
namespace {
using config::ConfigError;
using config::ConfigNode;

constexpr const char* kName = "test/ekf.yaml";

EkfConfig load(const std::string& doc) { return load_ekf_config(ConfigNode::load_string(doc, kName)); }

ConfigError error_of(const std::string& doc) {
  return config::config_error_of([](const ConfigNode& n) { return load_ekf_config(n); }, doc, kName);
}

// The shipped file loads, equals the defaults, and builds a filter.
TEST(EkfConfig, ShippedFileMatchesDefaults) {
  const EkfConfig c = load_ekf_file(paths::data_file("estimation/ekf.yaml"));
  const EkfConfig d;
  EXPECT_EQ(c.gravity_m_s2, d.gravity_m_s2);
  EXPECT_EQ(c.imu.gyro_noise_density, d.imu.gyro_noise_density);
  EXPECT_EQ(c.imu.gyro_random_walk, d.imu.gyro_random_walk);
  EXPECT_EQ(c.imu.accel_noise_density, d.imu.accel_noise_density);
  EXPECT_EQ(c.imu.accel_random_walk, d.imu.accel_random_walk);
  EXPECT_EQ(c.pose.position_sigma_m, d.pose.position_sigma_m);
  EXPECT_EQ(c.pose.attitude_sigma_rad, d.pose.attitude_sigma_rad);
  EXPECT_EQ(c.init.duration_s, d.init.duration_s);
  EXPECT_EQ(c.init.min_poses, d.init.min_poses);
  EXPECT_EQ(c.init.velocity_from_poses, d.init.velocity_from_poses);
  EXPECT_EQ(c.init.velocity_sigma_m_s, d.init.velocity_sigma_m_s);
  EXPECT_EQ(c.init.gyro_bias_sigma_rad_s, d.init.gyro_bias_sigma_rad_s);
  EXPECT_EQ(c.init.accel_bias_sigma_m_s2, d.init.accel_bias_sigma_m_s2);
  EXPECT_EQ(c.init.stationary_gyro_std_rad_s, d.init.stationary_gyro_std_rad_s);
  EXPECT_EQ(c.init.stationary_accel_tol_m_s2, d.init.stationary_accel_tol_m_s2);
  EXPECT_EQ(c.init.stationary_position_tol_m, d.init.stationary_position_tol_m);
  EXPECT_EQ(c.calibration.enabled, d.calibration.enabled);
  EXPECT_EQ(c.calibration.initial_scale, d.calibration.initial_scale);
  EXPECT_EQ(c.calibration.scale_sigma, d.calibration.scale_sigma);
  EXPECT_EQ(c.calibration.initial_p_BS, d.calibration.initial_p_BS);
  EXPECT_EQ(c.calibration.p_BS_sigma_m, d.calibration.p_BS_sigma_m);
  EXPECT_EQ(c.calibration.initial_rpy_BS_deg, d.calibration.initial_rpy_BS_deg);
  EXPECT_EQ(c.calibration.attitude_BS_sigma_rad, d.calibration.attitude_BS_sigma_rad);
  EXPECT_EQ(c.buffer_duration_s, d.buffer_duration_s);
  EXPECT_EQ(c.imu_rate_hz, d.imu_rate_hz);
  EXPECT_EQ(c.max_imu_gap_s, d.max_imu_gap_s);
  EXPECT_EQ(c.future_tolerance_s, d.future_tolerance_s);
  EXPECT_EQ(c.gate_chi2, d.gate_chi2);
  EXPECT_EQ(c.max_consecutive_rejections, d.max_consecutive_rejections);
  EXPECT_EQ(c.pose_timeout_s, d.pose_timeout_s);
  EXPECT_NO_THROW(PoseImuEkf{c});
}

// Nested keys are read into their fields.
TEST(EkfConfig, ReadsNestedKeys) {
  const EkfConfig c = load(
      "imu:\n  gyro_noise_density: 2.0e-4\npose:\n  position_sigma: 0.02\ninit:\n  min_poses: 3\n"
      "calibration:\n  enabled: true\n  initial_p_BS: [0.1, 0.0, -0.05]\nbuffer_duration: 0.5\n");
  EXPECT_EQ(c.imu.gyro_noise_density, 2.0e-4);
  EXPECT_EQ(c.pose.position_sigma_m, 0.02);
  EXPECT_EQ(c.init.min_poses, 3);
  EXPECT_TRUE(c.calibration.enabled);
  EXPECT_EQ(c.calibration.initial_p_BS, Eigen::Vector3d(0.1, 0.0, -0.05));
  EXPECT_EQ(c.buffer_duration_s, 0.5);
  EXPECT_EQ(PoseImuEkf{c}.error_dim(), kCalibratedDim);
}

// A negative noise density is named by its full key path and line.
TEST(EkfConfig, RejectsNegativeDensity) {
  const ConfigError e = error_of("gravity: 9.81\nimu:\n  accel_noise_density: -1.0e-3\n");
  EXPECT_EQ(e.key_path(), "imu.accel_noise_density");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.reason().find(">= 0"), std::string::npos) << e.what();
}

// NaN is not a number the loader accepts.
TEST(EkfConfig, RejectsNan) {
  const ConfigError e = error_of("pose:\n  position_sigma: .nan\n");
  EXPECT_EQ(e.key_path(), "pose.position_sigma");
  EXPECT_EQ(e.line(), 2);
}

// A typo is an unknown key: its map's path, the key in the reason, at the key's own line.
TEST(EkfConfig, RejectsUnknownKey) {
  const ConfigError e = error_of("init:\n  duration: 0.5\n  min_pose: 2\n");
  EXPECT_EQ(e.key_path(), "init");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.reason().find("unknown key 'min_pose'"), std::string::npos) << e.what();
}

// Values out of range are named with the reason.
TEST(EkfConfig, RejectsOutOfRangeValues) {
  EXPECT_EQ(error_of("pose_timeout: 0\n").key_path(), "pose_timeout");
  EXPECT_EQ(error_of("max_consecutive_rejections: 0\n").key_path(), "max_consecutive_rejections");
  EXPECT_EQ(error_of("buffer_duration: 20\n").key_path(), "buffer_duration");
  EXPECT_EQ(error_of("calibration:\n  scale_sigma: -0.1\n").key_path(), "calibration.scale_sigma");
  EXPECT_EQ(error_of("init:\n  min_poses: 1\n  velocity_from_poses: true\n").key_path(),
            "init.velocity_from_poses");
}

// The constructor refuses what the loader would (a config built in code).
TEST(EkfConfig, ConstructorRejectsInvalidConfig) {
  EkfConfig c;
  c.pose.position_sigma_m = 0.0;
  EXPECT_THROW(PoseImuEkf{c}, std::invalid_argument);
}

}  // namespace
}  // namespace mavstack::estimation
