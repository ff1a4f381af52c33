#pragma once

#include <memory>

#include "mavstack/allocation/geometry.hpp"

namespace mavstack::allocation {

/// 'quad_x': quadrotor, X; rotor i at 45 + (i-1)*90 deg.
/// Angles counter-clockwise from x_B seen from above,
/// hubs at the arm length l, z = 0, moment factor 1:
///   rotor      angle   position     spin
///   1         45 deg   front left   CCW (+1)
///   2        135 deg   rear left    CW (-1)
///   3        225 deg   rear right   CCW (+1)
///   4        315 deg   front right  CW (-1)
/// Takes no params. @throws config::ConfigError at allocation.params if any are given.
std::unique_ptr<Geometry> make_quad_x(const GeometryParams& params);

}  // namespace mavstack::allocation
