#pragma once

#include <memory>

#include "mavstack/allocation/geometry.hpp"

namespace mavstack::allocation {

/// 'quad_plus': quadrotor, +; rotor i at (i-1)*90 deg, rotor 1 on x_B.
/// Angles counter-clockwise from x_B seen from above,
/// hubs at the arm length l, z = 0, moment factor 1:
///   rotor      angle   position     spin
///   1          0 deg   front        CCW (+1)
///   2         90 deg   left         CW (-1)
///   3        180 deg   rear         CCW (+1)
///   4        270 deg   right        CW (-1)
/// Takes no params. @throws config::ConfigError at allocation.params if any are given.
std::unique_ptr<Geometry> make_quad_plus(const GeometryParams& params);

}  // namespace mavstack::allocation
