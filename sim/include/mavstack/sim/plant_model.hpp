#pragma once
// The physical vehicle the plant simulates: rigid body, rotors, motors.

#include <Eigen/Core>
#include <vector>

#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::sim {

constexpr int kMaxRotors = 8;

/// Per-rotor values without heap allocation (at most kMaxRotors entries).
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxRotors, 1>;

/// One rotor. Spin convention (shared with vehicle::RotorDescription): spin = +1 means the rotor
/// turns counter-clockwise seen from above (its angular velocity is along +z_B). The air drag on
/// the blades, reacted through the motor, gives the body a torque -spin * k_m * F about z_B, so the
/// yaw row of the allocation matrix A (eq. 15) holds -spin: FireFly hexa_x rotor 1 (A yaw entry -1)
/// has spin +1, rotor 2 spin -1, and so on alternating.
struct RotorSpec {
  Eigen::Vector3d position_B;  // hub position (m), body frame B
  int spin;                    // +1 counter-clockwise seen from above, -1 clockwise
  double force_constant;       // k_n: thrust F = k_n n^2 along z_B (N s^2/rad^2)
  double moment_constant;      // k_m: drag torque magnitude M = k_m F (m)
};

/// Everything the physics needs about the vehicle. Validated by the Plant constructor.
struct PlantModel {
  double mass_kg{1.0};
  Eigen::Matrix3d inertia_kgm2{Eigen::Matrix3d::Identity()};  // about the CoM, in B
  double gravity_m_s2{9.81};                                  // along -z_W
  std::vector<RotorSpec> rotors;                              // 1..kMaxRotors
  double rotor_speed_min_rad_s{0.0};        // idle while armed; commands are clamped up to it
  double rotor_speed_max_rad_s{1000.0};     // commands are clamped down to it
  double motor_time_constant_up_s{0.01};    // first-order lag while speeding up
  double motor_time_constant_down_s{0.01};  // first-order lag while slowing down
  double rotor_speed_unit_rad_s{50.75 / 60.0 * 2.0 * EIGEN_PI};  // c_m of eq. 19
};

/// The vehicle description (physical form: the lumped form has no mass and fails Plant's checks)
/// plus a rotor layout (positions and spins, e.g. from the allocation geometry plugin); every rotor
/// gets the description's k_n, and its own k_m if it has one, else the description's.
PlantModel make_plant_model(const vehicle::VehicleDescription& description,
                            const std::vector<vehicle::RotorDescription>& rotors);

}  // namespace mavstack::sim
