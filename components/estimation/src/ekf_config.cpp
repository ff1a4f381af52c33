#include "mavstack/estimation/ekf_config.hpp"

#include <string>

#include "mavstack/config/config_node.hpp"

namespace mavstack::estimation {
namespace {

using config::ConfigNode;

void positive(const ConfigNode& node, double value, const char* key) {
  node.check(value > 0.0, key, "must be > 0");
}
void non_negative(const ConfigNode& node, double value, const char* key) {
  node.check(value >= 0.0, key, "must be >= 0");
}

void load_imu(const ConfigNode& node, ImuNoiseConfig* c) {
  node.reject_unknown_keys(
      {"gyro_noise_density", "gyro_random_walk", "accel_noise_density", "accel_random_walk"});
  node.read_optional("gyro_noise_density", &c->gyro_noise_density);
  node.read_optional("gyro_random_walk", &c->gyro_random_walk);
  node.read_optional("accel_noise_density", &c->accel_noise_density);
  node.read_optional("accel_random_walk", &c->accel_random_walk);
  non_negative(node, c->gyro_noise_density, "gyro_noise_density");
  non_negative(node, c->gyro_random_walk, "gyro_random_walk");
  non_negative(node, c->accel_noise_density, "accel_noise_density");
  non_negative(node, c->accel_random_walk, "accel_random_walk");
}

void load_pose(const ConfigNode& node, PoseNoiseConfig* c) {
  node.reject_unknown_keys({"position_sigma", "attitude_sigma"});
  node.read_optional("position_sigma", &c->position_sigma_m);
  node.read_optional("attitude_sigma", &c->attitude_sigma_rad);
  positive(node, c->position_sigma_m, "position_sigma");
  positive(node, c->attitude_sigma_rad, "attitude_sigma");
}

void load_init(const ConfigNode& node, InitConfig* c) {
  node.reject_unknown_keys({"duration", "min_poses", "velocity_from_poses", "velocity_sigma",
                            "gyro_bias_sigma", "accel_bias_sigma", "stationary_gyro_std",
                            "stationary_accel_tol", "stationary_position_tol"});
  node.read_optional("duration", &c->duration_s);
  node.read_optional("min_poses", &c->min_poses);
  node.read_optional("velocity_from_poses", &c->velocity_from_poses);
  node.read_optional("velocity_sigma", &c->velocity_sigma_m_s);
  node.read_optional("gyro_bias_sigma", &c->gyro_bias_sigma_rad_s);
  node.read_optional("accel_bias_sigma", &c->accel_bias_sigma_m_s2);
  node.read_optional("stationary_gyro_std", &c->stationary_gyro_std_rad_s);
  node.read_optional("stationary_accel_tol", &c->stationary_accel_tol_m_s2);
  node.read_optional("stationary_position_tol", &c->stationary_position_tol_m);
  non_negative(node, c->duration_s, "duration");
  node.check(c->min_poses >= 1, "min_poses", "must be >= 1");
  node.check(!c->velocity_from_poses || c->min_poses >= 2, "velocity_from_poses",
             "needs min_poses >= 2");
  positive(node, c->velocity_sigma_m_s, "velocity_sigma");
  positive(node, c->gyro_bias_sigma_rad_s, "gyro_bias_sigma");
  positive(node, c->accel_bias_sigma_m_s2, "accel_bias_sigma");
  positive(node, c->stationary_gyro_std_rad_s, "stationary_gyro_std");
  positive(node, c->stationary_accel_tol_m_s2, "stationary_accel_tol");
  positive(node, c->stationary_position_tol_m, "stationary_position_tol");
}

void load_calibration(const ConfigNode& node, CalibrationConfig* c) {
  node.reject_unknown_keys({"enabled", "initial_scale", "scale_sigma", "initial_p_BS",
                            "p_BS_sigma", "initial_rpy_BS_deg", "attitude_BS_sigma"});
  node.read_optional("enabled", &c->enabled);
  node.read_optional("initial_scale", &c->initial_scale);
  node.read_optional("scale_sigma", &c->scale_sigma);
  node.read_optional("initial_p_BS", &c->initial_p_BS);
  node.read_optional("p_BS_sigma", &c->p_BS_sigma_m);
  node.read_optional("initial_rpy_BS_deg", &c->initial_rpy_BS_deg);
  node.read_optional("attitude_BS_sigma", &c->attitude_BS_sigma_rad);
  positive(node, c->initial_scale, "initial_scale");
  positive(node, c->scale_sigma, "scale_sigma");
  positive(node, c->p_BS_sigma_m, "p_BS_sigma");
  node.check((c->initial_rpy_BS_deg.array().abs() <= 180.0).all(), "initial_rpy_BS_deg",
             "angles must be within [-180, 180] deg");
  positive(node, c->attitude_BS_sigma_rad, "attitude_BS_sigma");
}

}  // namespace

EkfConfig load_ekf_config(const ConfigNode& node, const std::vector<std::string_view>& also_known) {
  EkfConfig c;
  std::vector<std::string_view> known{"gravity", "imu", "pose", "init", "calibration", "buffer_duration",
                                      "imu_rate_hz", "max_imu_gap", "future_tolerance", "gate_chi2",
                                      "max_consecutive_rejections", "pose_timeout"};
  known.insert(known.end(), also_known.begin(), also_known.end());
  node.reject_unknown_keys(known);
  node.read_optional("gravity", &c.gravity_m_s2);
  positive(node, c.gravity_m_s2, "gravity");
  if (node.has("imu")) load_imu(node.child("imu"), &c.imu);
  if (node.has("pose")) load_pose(node.child("pose"), &c.pose);
  if (node.has("init")) load_init(node.child("init"), &c.init);
  if (node.has("calibration")) load_calibration(node.child("calibration"), &c.calibration);
  node.read_optional("buffer_duration", &c.buffer_duration_s);
  node.read_optional("imu_rate_hz", &c.imu_rate_hz);
  node.read_optional("max_imu_gap", &c.max_imu_gap_s);
  node.read_optional("future_tolerance", &c.future_tolerance_s);
  node.read_optional("gate_chi2", &c.gate_chi2);
  node.read_optional("max_consecutive_rejections", &c.max_consecutive_rejections);
  node.read_optional("pose_timeout", &c.pose_timeout_s);
  positive(node, c.buffer_duration_s, "buffer_duration");
  positive(node, c.imu_rate_hz, "imu_rate_hz");
  node.check(c.buffer_duration_s * c.imu_rate_hz <= 10000.0, "buffer_duration",
             "buffer_duration * imu_rate_hz must be <= 10000 samples");
  positive(node, c.max_imu_gap_s, "max_imu_gap");
  non_negative(node, c.future_tolerance_s, "future_tolerance");
  positive(node, c.gate_chi2, "gate_chi2");
  node.check(c.max_consecutive_rejections >= 1, "max_consecutive_rejections", "must be >= 1");
  positive(node, c.pose_timeout_s, "pose_timeout");
  return c;
}

EkfConfig load_ekf_file(const std::string& path) {
  return load_ekf_config(ConfigNode::load_file(path));
}

}  // namespace mavstack::estimation
