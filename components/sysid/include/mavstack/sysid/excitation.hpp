#pragma once
// Excitation flight for identification (Sec. III-D, Fig. 5), in the plant core, in-process: a
// test/tool-only controller that knows the plant's true model (it is not the stack's controller)
// holds a hover point while adding rate chirps of about +-2 rad/s per axis and a thrust sine.
// Loaded from deploy/scenarios/excitation.yaml (every key documented there).
#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>

#include "mavstack/sim/plant.hpp"
#include "mavstack/sim/plant_model.hpp"
#include "mavstack/sim/sim_config.hpp"

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config
namespace mavstack::allocation {
class Geometry;
}  // namespace mavstack::allocation
namespace mavstack::vehicle {
struct VehicleDescription;
}  // namespace mavstack::vehicle

namespace mavstack::sysid {

/// A rate chirp on one body axis: the attitude offset is env(t) A / w(t) sin(phi(t)), so its rate
/// is about env(t) A cos(phi(t)), the frequency sweeping linearly from f_start to f_end.
struct AxisExcitation {
  double start_s{0.0};             // >= 0
  double duration_s{0.0};          // 0: axis not excited
  double amplitude_rad_s{2.0};     // rate amplitude A (rad/s), >= 0
  double frequency_start_hz{0.7};  // > 0
  double frequency_end_hz{1.5};    // > 0
  double ramp_s{0.5};              // raised-cosine fade in and out (s), >= 0, <= duration / 2
};

/// T(t) = T_hold + env(t) A sin(2 pi f t): collective thrust variation (m/s^2) around hover.
struct ThrustExcitation {
  double start_s{0.0};
  double duration_s{0.0};
  double amplitude_m_s2{2.0};
  double frequency_hz{0.5};
  double ramp_s{0.5};
};

struct ExcitationScenario {
  std::string vehicle_file;     // resolved against the scenario file's folder
  std::string sim_file;         // plant sensors/noise (deploy/sim/*.yaml), empty: SimConfig defaults
  double duration_s{30.0};      // flight length (s), > 0
  Eigen::Vector3d hover_position_W{0.0, 0.0, 2.0};  // starts here in the air at rest (m), z > 0
  std::array<AxisExcitation, 3> axes;  // roll, pitch, yaw
  ThrustExcitation thrust;
};

/// Strict loader. @throws config::ConfigError naming file, line, key and reason.
ExcitationScenario load_excitation_scenario(const config::ConfigNode& node);
ExcitationScenario load_excitation_file(const std::string& path);

/// The excitation signals at t (s, from the scenario's start): attitude offset R_exc, its body rate
/// (rad/s) and the collective thrust offset (m/s^2). Also what the `excitation` component adds to the
/// outer loop's commands when the excitation is flown through the stack.
Eigen::Matrix3d excitation_attitude(const ExcitationScenario& scenario, double t_s);
Eigen::Vector3d excitation_rate_B(const ExcitationScenario& scenario, double t_s);
double excitation_thrust_offset(const ExcitationScenario& scenario, double t_s);

/// The plant model of a physical-form vehicle with the geometry's rotor layout.
sim::PlantModel plant_model(const vehicle::VehicleDescription& vehicle, const allocation::Geometry& geometry);

/// Position hold (PD), geometric attitude control towards R_des(a_des) R_exc(t) with rate and
/// angular acceleration feed-forward of the excitation, the plant's own mixing inverted.
class ExcitationController {
 public:
  ExcitationController(const sim::PlantModel& model, const ExcitationScenario& scenario);
  sim::RotorCommand update(const sim::GroundTruth& truth) const;

 private:
  sim::PlantModel model_;
  ExcitationScenario scenario_;
  Eigen::Matrix<double, Eigen::Dynamic, 4> unmix_;
};

struct ExcitationStats {
  double max_position_error_m{0.0};          // from the hover point
  Eigen::Vector3d max_rate_B{Eigen::Vector3d::Zero()};  // per axis |w| (rad/s)
  double min_rotor_speed_rad_s{0.0}, max_rotor_speed_rad_s{0.0};
  bool touched_ground{false};
};

/// Flies the scenario on a plant (1 ms steps, lockstep): on_step gets every step's outputs
/// (the initial samples first).
ExcitationStats fly_excitation(const sim::PlantModel& model, const sim::SimConfig& config,
                               const ExcitationScenario& scenario,
                               const std::function<void(const sim::StepOutputs&)>& on_step);

}  // namespace mavstack::sysid
