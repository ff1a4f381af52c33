#pragma once

#include <memory>

#include "mavstack/allocation/geometry.hpp"

namespace mavstack::allocation {

/// 'hexa_plus': hexacopter, +; rotor i at (i-1)*60 deg, rotor 1 on x_B.
/// Angles counter-clockwise from x_B seen from above,
/// hubs at the arm length l, z = 0, moment factor 1:
///   rotor      angle   position     spin
///   1          0 deg   front        CCW (+1)
///   2         60 deg   front left   CW (-1)
///   3        120 deg   rear left    CCW (+1)
///   4        180 deg   rear         CW (-1)
///   5        240 deg   rear right   CCW (+1)
///   6        300 deg   front right  CW (-1)
/// Takes no params. @throws config::ConfigError at allocation.params if any are given.
std::unique_ptr<Geometry> make_hexa_plus(const GeometryParams& params);

}  // namespace mavstack::allocation
