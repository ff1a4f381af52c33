#include "mavstack/allocation/geometry.hpp"

#include <cmath>
#include <utility>

namespace mavstack::allocation {

Eigen::Matrix<double, 4, Eigen::Dynamic> Geometry::allocation_matrix() const {
  const std::vector<Rotor> layout = rotors();
  Eigen::Matrix<double, 4, Eigen::Dynamic> a(4, static_cast<Eigen::Index>(layout.size()));
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const Rotor& rotor = layout[i];
    // Eq. (15): roll from y, pitch from -x (thrust ahead of the centre pitches nose up, i.e.
    // negative about y_B), yaw from the drag torque, which opposes the spin.
    a.col(static_cast<Eigen::Index>(i)) << rotor.position_l.y(), -rotor.position_l.x(),
        -rotor.spin * rotor.moment_factor, 1.0;
  }
  return a;
}

RotorListGeometry::RotorListGeometry(std::string name, std::vector<Rotor> rotors)
    : name_(std::move(name)), rotors_(std::move(rotors)) {}

std::vector<Rotor> ring_of_rotors(int count, double first_angle_deg, int first_spin) {
  std::vector<Rotor> rotors;
  for (int i = 0; i < count; ++i) {
    const double angle = (first_angle_deg + 360.0 * i / count) * EIGEN_PI / 180.0;
    // Exact zeros for the axis-aligned arms of + layouts keep A's rows exactly balanced.
    const double x = std::abs(std::cos(angle)) < 1e-15 ? 0.0 : std::cos(angle);
    const double y = std::abs(std::sin(angle)) < 1e-15 ? 0.0 : std::sin(angle);
    rotors.push_back({Eigen::Vector3d(x, y, 0.0), i % 2 == 0 ? first_spin : -first_spin, 1.0});
  }
  return rotors;
}

}  // namespace mavstack::allocation
