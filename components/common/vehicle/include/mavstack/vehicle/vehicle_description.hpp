#pragma once

#include <optional>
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
  std::optional<double> moment_constant;  // k_m of this rotor (m), > 0; absent: rotor.moment_constant
                                          // (physical form only)
};

/// The description of a multicopter shared by controller, allocator and simulator, in one of two
/// forms: physical (mass, inertia, k_n, k_m: Eq. 16) or lumped (k of Eq. 18, as identified in
/// flight, Sec. III-D). The fields marked "physical form only" are NaN in the lumped form; use
/// lumped_parameters() wherever only k is needed. Loaded and validated once at start-up (see
/// load_vehicle_description for the YAML layout).
struct VehicleDescription {
  std::string name;
  double mass_kg;                     // m > 0 (physical form only)
  Eigen::Matrix3d inertia_kgm2;       // about the centre of mass in B, symmetric positive definite
                                      // (physical form only)
  double arm_length_m;                // l > 0, boom length (Eq. 16)
  double rotor_force_constant;        // k_n > 0, F = k_n n^2 (N s^2/rad^2) (physical form only)
  double rotor_moment_constant;       // k_m > 0, M = k_m F (m) (physical form only)
  std::optional<Eigen::Vector4d> lumped_k;  // lumped form: [k_wx, k_wy, k_wz, k_T] of Eq. 18, each
                                            // > 0, n in rad/s; absent in the physical form
  double rotor_speed_min_rad_s;       // >= 0
  double rotor_speed_max_rad_s;       // > rotor_speed_min_rad_s
  double motor_time_constant_up_s;    // > 0, first-order lag while speeding up
  double motor_time_constant_down_s;  // > 0, first-order lag while slowing down
  std::string geometry;          // allocation geometry plugin name, e.g. "hexa_x"; an identifier,
                                 // checked against the plugin registry later, not here
  std::string geometry_library;  // shared library providing the geometry; empty = built-in
  std::vector<RotorDescription> rotors;  // geometry "generic" only: 1..8 rotors
  std::vector<int> failed_rotors;        // rotors known to be lost, numbered from 1 as in the YAML;
                                         // checked against the geometry's rotor count later
  double rotor_speed_unit_rad_s;         // c_m of Eq. 19, c_rpm / 60 * 2 pi (rad/s per unit)
  double gravity_m_s2 = 9.81;
};

/// Strict loader: unknown keys are errors, vehicle facts are required, every value validated.
///   name, arm_length, gravity (optional), and either
///     physical: mass, inertia ([Ixx, Iyy, Izz] or a 3x3 matrix), rotor.force_constant and
///               rotor.moment_constant, or
///     lumped:   lumped: {k_wx, k_wy, k_wz, k_T} (Eq. 18) and none of the four above;
///   rotor: {[force_constant, moment_constant,] speed_min, speed_max, time_constant_up,
///           time_constant_down, speed_unit_rpm (optional, default 50.75 as on the FireFly)}
///   allocation: {geometry, library (optional), params (optional map, read by the geometry),
///                rotors (generic only: [{position, spin, moment_constant (optional)}]),
///                failed_rotors (optional, rotor numbers from 1)}
/// See deploy/vehicles/firefly.yaml and firefly_lumped.yaml. @throws config::ConfigError naming
/// file, line and key.
VehicleDescription load_vehicle_description(const config::ConfigNode& node);

/// Loads `path` and reads its root with load_vehicle_description. @throws config::ConfigError.
VehicleDescription load_vehicle_file(const std::string& path);

/// k = [k_wx, k_wy, k_wz, k_T] of Eq. 18 for either form. Physical form, Eq. 16 folded into 18:
/// k_wx = l k_n / Ixx, k_wy = l k_n / Iyy, k_wz = k_n k_m / Izz, k_T = k_n / m. Only the diagonal
/// of the inertia is used (as Eq. 16's I = diag(Ixx, Iyy, Izz, m)): off-diagonal products of
/// inertia would couple the axes, which one gain per row cannot express.
Eigen::Vector4d lumped_parameters(const VehicleDescription& vehicle);

}  // namespace mavstack::vehicle
