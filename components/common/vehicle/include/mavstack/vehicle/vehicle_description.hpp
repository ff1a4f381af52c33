#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config

namespace mavstack::vehicle {

/// One rotor of a 'generic' layout; built-in geometries compute their rotor positions.
struct RotorDescription {
  Eigen::Vector3d position_B;  // rotor hub (m), body frame B (x forward, y left, z up)
  int spin;                    // +1 counter-clockwise seen from above, -1 clockwise
};

/// The physical description of a multicopter shared by controller, allocator and simulator.
/// Loaded and validated once at start-up (see load_vehicle_description for the YAML layout).
struct VehicleDescription {
  std::string name;
  double mass_kg;                     // m > 0
  Eigen::Matrix3d inertia_kgm2;       // about the centre of mass in B, symmetric positive definite
  double arm_length_m;                // l > 0, boom length (Eq. 16)
  double rotor_force_constant;        // k_n > 0, F = k_n n^2 (N s^2/rad^2)
  double rotor_moment_constant;       // k_m > 0, M = k_m F (m)
  double rotor_speed_min_rad_s;       // >= 0
  double rotor_speed_max_rad_s;       // > rotor_speed_min_rad_s
  double motor_time_constant_up_s;    // > 0, first-order lag while speeding up
  double motor_time_constant_down_s;  // > 0, first-order lag while slowing down
  std::string geometry;          // allocation geometry plugin name, e.g. "hexa_x"; an identifier,
                                 // checked against the plugin registry later, not here
  std::string geometry_library;  // shared library providing the geometry; empty = built-in
  std::vector<RotorDescription> rotors;  // geometry "generic" only: 1..8 rotors
  double rotor_speed_unit_rad_s;         // c_m of Eq. 19, c_rpm / 60 * 2 pi (rad/s per unit)
  double gravity_m_s2 = 9.81;
};

/// Strict loader: unknown keys are errors, vehicle facts are required, every value validated.
///   name, mass, inertia ([Ixx, Iyy, Izz] or a 3x3 matrix), arm_length, gravity (optional),
///   rotor: {force_constant, moment_constant, speed_min, speed_max, time_constant_up,
///           time_constant_down, speed_unit_rpm (optional, default 50.75 as on the FireFly)}
///   allocation: {geometry, library (optional), rotors (generic only: [{position, spin}])}
/// See deploy/vehicles/firefly.yaml. @throws config::ConfigError naming file, line and key.
VehicleDescription load_vehicle_description(const config::ConfigNode& node);

/// Loads `path` and reads its root with load_vehicle_description. @throws config::ConfigError.
VehicleDescription load_vehicle_file(const std::string& path);

}  // namespace mavstack::vehicle
