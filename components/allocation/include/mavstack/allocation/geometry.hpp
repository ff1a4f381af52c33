#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config

namespace mavstack::vehicle {
struct VehicleDescription;
}  // namespace mavstack::vehicle

namespace mavstack::allocation {

/// Most rotors any layout may have: RotorCommand.speed_rad_s[8] (idl/mavstack/msg/control.idl).
inline constexpr int kMaxRotors = 8;

/// One rotor of a layout. Its thrust acts along +z_B; its drag torque opposes its spin.
struct Rotor {
  Eigen::Vector3d position_l;  // hub in body frame B (x forward, y left, z up), in units of the
                               // arm length l (a hub on a boom of length l has x^2 + y^2 = 1)
  int spin;                    // +1 counter-clockwise seen from above, -1 clockwise
  double moment_factor;        // this rotor's k_m over the vehicle's k_m (1 for built-ins), > 0
};

/// A rotor layout, shared by the allocator (through A) and the simulator (through rotors()).
/// allocation_matrix() is A of Eq. (15), derived once here from rotors(): rows roll (y_i / l),
/// pitch (-x_i / l), yaw (-spin_i * moment_factor_i: a CCW rotor's drag torque turns the body
/// CW), thrust (1); one column per rotor; dimensionless (scaling lives in k of Eq. 18).
/// Implementations know nothing about the solver.
class Geometry {
 public:
  virtual ~Geometry() = default;
  virtual std::string_view name() const = 0;
  /// Rotors in motor index order (rotor 1 first); 1..kMaxRotors of them.
  virtual std::vector<Rotor> rotors() const = 0;

  int rotor_count() const { return static_cast<int>(rotors().size()); }
  /// A of Eq. (15), 4 x rotor_count().
  Eigen::Matrix<double, 4, Eigen::Dynamic> allocation_matrix() const;
};

/// A layout given as a fixed rotor list: every built-in, and a convenience for plugins.
class RotorListGeometry final : public Geometry {
 public:
  RotorListGeometry(std::string name, std::vector<Rotor> rotors);
  std::string_view name() const override { return name_; }
  std::vector<Rotor> rotors() const override { return rotors_; }

 private:
  std::string name_;
  std::vector<Rotor> rotors_;
};

/// `count` rotors evenly spaced on the unit circle, rotor i (from 1) at
/// first_angle_deg + (i - 1) * 360 / count counter-clockwise from x_B seen from above, spins
/// alternating starting with `first_spin`; z = 0, moment factor 1.
std::vector<Rotor> ring_of_rotors(int count, double first_angle_deg, int first_spin);

/// What a geometry factory may read when the vehicle file selects it.
struct GeometryParams {
  const vehicle::VehicleDescription& vehicle;  // arm length, generic rotor list, k_m
  const config::ConfigNode& allocation;        // the file's `allocation` map: where to report
                                               // errors; a plugin reads its own `params` here
};

/// Creates a layout. @throws config::ConfigError (located via params.allocation) if the
/// vehicle does not fit the layout.
using GeometryFactory = std::unique_ptr<Geometry> (*)(const GeometryParams& params);

}  // namespace mavstack::allocation
