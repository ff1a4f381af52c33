#pragma once
// Test fixtures shared by the sim tests: the FireFly from deploy/vehicles with its hexa_x layout
// computed here (the allocation geometry plugin is wired in by the node, not by the core).

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "mavstack/common/paths.hpp"
#include "mavstack/sim/plant.hpp"
#include "mavstack/sim/plant_model.hpp"
#include "mavstack/sim/sim_config.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::sim::test {

constexpr double kPi = 3.14159265358979323846;
constexpr int kHexaRotors = 6;
constexpr double kFireFlyArm = 0.215;  // m, as in deploy/vehicles/firefly.yaml

inline std::string deploy_path(const std::string& relative) {
  return paths::data_file(relative);
}

/// hexa_x of PAPER-NOTES eq. 15: rotor i (1-based) at 30 + (i-1) 60 deg from x_B, CCW seen from
/// above; yaw row of A = -spin = [-1 1 -1 1 -1 1], so spins are [+1 -1 +1 -1 +1 -1].
inline std::vector<vehicle::RotorDescription> hexa_x_rotors(double arm_m) {
  std::vector<vehicle::RotorDescription> rotors;
  for (int i = 0; i < kHexaRotors; ++i) {
    const double angle = (30.0 + 60.0 * i) * kPi / 180.0;
    rotors.push_back({Eigen::Vector3d(arm_m * std::cos(angle), arm_m * std::sin(angle), 0.0),
                      i % 2 == 0 ? 1 : -1, std::nullopt});
  }
  return rotors;
}

inline PlantModel firefly_model() {
  const vehicle::VehicleDescription d =
      vehicle::load_vehicle_file(deploy_path("vehicles/firefly.yaml"));
  return make_plant_model(d, hexa_x_rotors(d.arm_length_m));
}

/// n_h = sqrt(m g / (N k_n)): every rotor at this speed carries 1/N of the weight.
inline double hover_speed(const PlantModel& m) {
  return std::sqrt(m.mass_kg * m.gravity_m_s2 /
                   (static_cast<double>(m.rotors.size()) * m.rotors[0].force_constant));
}

/// Defaults with every noise source, drag, wind and fault off: the physics alone.
inline SimConfig quiet_config() {
  SimConfig c;
  c.imu.gyro_noise_density = 0.0;
  c.imu.gyro_random_walk = 0.0;
  c.imu.accel_noise_density = 0.0;
  c.imu.accel_random_walk = 0.0;
  c.pose.position_sigma_m = 0.0;
  c.pose.attitude_sigma_deg = 0.0;
  c.aerodynamics.body_drag.setZero();
  c.aerodynamics.rotor_drag = 0.0;
  return c;
}

inline RotorCommand uniform_command(double speed_rad_s, bool armed = true) {
  RotorCommand command;
  command.armed = armed;
  command.speed_rad_s = RotorVector::Constant(kHexaRotors, speed_rad_s);
  return command;
}

/// A state in the air at rest (level, yaw 0) with every rotor at `speed_rad_s`.
inline PlantState airborne_state(const Eigen::Vector3d& p_W, double speed_rad_s) {
  PlantState s;
  s.body.p_W = p_W;
  s.rotor_speed_rad_s = RotorVector::Constant(kHexaRotors, speed_rad_s);
  s.landed = false;
  return s;
}

constexpr std::uint64_t kMs = 1000000;  // ns

}  // namespace mavstack::sim::test
