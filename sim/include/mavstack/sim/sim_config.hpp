#pragma once
// Plant simulator configuration: a plain struct with the paper's test conditions (Sec. V) as
// defaults, and its strict loader. Every key is documented in deploy/sim/default.yaml.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config

namespace mavstack::sim {

/// IMU at the centre of mass, axes along B. Defaults: ADIS16448 datasheet noise densities;
/// bias random walks as used for the ADIS16448 in RotorS/Kalibr (the datasheet gives none).
struct ImuConfig {
  double rate_hz{1000.0};
  double gyro_noise_density{1.1519e-4};  // rad/s/sqrt(Hz) (0.0066 deg/s/sqrt(Hz))
  double gyro_random_walk{3.8785e-5};    // bias random walk, rad/s^2/sqrt(Hz)
  Eigen::Vector3d gyro_initial_bias{Eigen::Vector3d::Zero()};   // rad/s, B
  double accel_noise_density{2.2556e-3};                        // m/s^2/sqrt(Hz) (0.23 mg/sqrt(Hz))
  double accel_random_walk{6.0e-3};                             // bias random walk, m/s^3/sqrt(Hz)
  Eigen::Vector3d accel_initial_bias{Eigen::Vector3d::Zero()};  // m/s^2, B
};

/// Motion-capture-like pose (Sec. V: 20 Hz, sigma 1 cm).
struct PoseSensorConfig {
  double rate_hz{20.0};
  double position_sigma_m{0.01};   // per axis, W
  double attitude_sigma_deg{0.5};  // per axis of a small body-frame rotation
  double latency_s{0.0};           // delivered this long after the time it is valid, >= 0
};

/// Dryden gusts, longitudinal form of MIL-F-8785C on each W axis (see dryden_gusts.hpp).
struct GustConfig {
  bool enabled{false};
  Eigen::Vector3d sigma_m_s{1.5, 1.5, 0.77};         // turbulence intensity per W axis (m/s)
  Eigen::Vector3d length_scale_m{23.0, 23.0, 3.05};  // per W axis (m)
  double airspeed_m_s{0.0};  // V of Taylor's frozen field; 0: |mean wind|, at least 0.5 m/s
};

struct WindConfig {
  Eigen::Vector3d mean_W{Eigen::Vector3d::Zero()};  // constant wind (m/s), W
  GustConfig gusts;
};

/// Aerodynamic drag, linear in the air-relative velocity (v - wind).
struct AerodynamicsConfig {
  Eigen::Vector3d body_drag{0.06, 0.06, 0.12};  // F_B = -body_drag .* v_air_B (N/(m/s)), B axes
  double rotor_drag{8.06428e-5};  // per rotor F = -rotor_drag * n * (in-plane v_air at the hub)
                                  // (N/(m/s) per rad/s); RotorS FireFly value
};

struct RotorLossFault {
  double time_s{0.0};
  int rotor_index{0};           // 0-based index into the plant's rotor list
  double thrust_fraction{0.0};  // 0 = lost, 1 = healthy; scales F and M of that rotor
};

// A motor that stops (an ESC or motor failure): from `time` on it ignores its commands and spins down
// with time_constant_down; the measured speed shows it (unlike rotor_loss, where it keeps spinning).
struct MotorStopFault {
  double time_s{0.0};
  int rotor_index{0};  // 0-based
};

struct PoseDropoutFault {
  double start_s{0.0};
  double duration_s{0.0};  // no pose valid in [start, start + duration)
};

struct ImuSpikeFault {
  double time_s{0.0};  // added to the first IMU sample stamped at or after this time
  Eigen::Vector3d gyro_B{Eigen::Vector3d::Zero()};   // rad/s
  Eigen::Vector3d accel_B{Eigen::Vector3d::Zero()};  // m/s^2
};

// A fraction of the poses, drawn at random, is off by a distance in [min_m, max_m] in a random direction
// (a motion-capture marker swap or reflection).
struct PoseOutlierFault {
  double fraction{0.0};  // in [0, 1]; 0: none
  double min_m{0.3};
  double max_m{1.0};
};

struct FaultSchedule {
  std::vector<RotorLossFault> rotor_losses;
  std::vector<MotorStopFault> motor_stops;
  std::vector<PoseDropoutFault> pose_dropouts;
  std::vector<ImuSpikeFault> imu_spikes;
  PoseOutlierFault pose_outliers;
};

struct SimConfig {
  std::uint64_t seed{1};  // every noise source derives its own generator from it
  double step_s{0.001};   // base step; gusts are updated once per base step
  int substeps{4};        // RK4 steps per base step; the substep is the plant's time grid
  Eigen::Vector3d initial_position_W{Eigen::Vector3d::Zero()};  // z = 0: starts landed
  double initial_yaw_deg{0.0};
  AerodynamicsConfig aerodynamics;
  WindConfig wind;
  ImuConfig imu;
  PoseSensorConfig pose;
  double rotor_speeds_rate_hz{1000.0};  // measured (quantized) rotor speeds
  double ground_truth_rate_hz{1000.0};
  FaultSchedule faults;
};

/// Integration substep in ns; the time grid of the plant (step_s / substeps, rounded).
std::uint64_t substep_ns(const SimConfig& config);

/// Strict loader: unknown keys are errors, every key optional with the defaults above; sensor
/// periods must be whole multiples of the substep (so samples fall on the grid exactly). Fault
/// times and the pose latency take effect at the first grid time at or after them.
/// @throws config::ConfigError naming file, line and key path.
SimConfig load_sim_config(const config::ConfigNode& node);

/// Loads `path` and reads its root with load_sim_config. @throws config::ConfigError.
SimConfig load_sim_file(const std::string& path);

}  // namespace mavstack::sim
