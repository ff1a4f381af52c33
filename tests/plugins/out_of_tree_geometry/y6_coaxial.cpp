// 'y6_coaxial': three arms in a Y (two ahead, one behind), a coaxial pair on each, top rotor
// CCW and bottom rotor CW, so each pair's drag torques oppose and yaw comes from their difference.
//   rotor  arm angle  position          spin
//   1         60 deg  front left, top   CCW (+1)
//   2         60 deg  front left, bottom CW (-1)
//   3        180 deg  rear, top         CCW (+1)
//   4        180 deg  rear, bottom      CW (-1)
//   5        300 deg  front right, top  CCW (+1)
//   6        300 deg  front right, bottom CW (-1)
// Hubs at the arm length l, top and bottom 0.1 l above and below the arm (z only matters to the
// simulator: A of Eq. 15 uses x and y). Optional params: {moment_factor_bottom: > 0, default 1}.
#include <cmath>
#include <memory>

#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/config/config_node.hpp"

namespace {

using mavstack::allocation::Geometry;
using mavstack::allocation::GeometryParams;
using mavstack::allocation::GeometryRegistry;
using mavstack::allocation::Rotor;
using mavstack::allocation::RotorListGeometry;

std::unique_ptr<Geometry> make_y6_coaxial(const GeometryParams& params) {
  double bottom_factor = 1.0;
  if (params.allocation.has("params")) {
    const mavstack::config::ConfigNode p = params.allocation.child("params");
    p.reject_unknown_keys({"moment_factor_bottom"});
    p.read_optional("moment_factor_bottom", &bottom_factor);
    p.check(bottom_factor > 0.0, "moment_factor_bottom", "must be > 0");
  }
  std::vector<Rotor> rotors;
  for (const double arm_deg : {60.0, 180.0, 300.0}) {
    const double a = arm_deg * EIGEN_PI / 180.0;
    rotors.push_back({Eigen::Vector3d(std::cos(a), std::sin(a), 0.1), +1, 1.0});
    rotors.push_back({Eigen::Vector3d(std::cos(a), std::sin(a), -0.1), -1, bottom_factor});
  }
  return std::make_unique<RotorListGeometry>("y6_coaxial", std::move(rotors));
}

void register_y6(GeometryRegistry& registry) { registry.add("y6_coaxial", &make_y6_coaxial); }

}  // namespace

MAVSTACK_GEOMETRY_PLUGIN(register_y6)
