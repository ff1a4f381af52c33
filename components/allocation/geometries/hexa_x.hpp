#pragma once

#include <memory>

#include "mavstack/allocation/geometry.hpp"

namespace mavstack::allocation {

/// 'hexa_x': hexacopter, X; Sec. III-C, Eq. (15): rotor i at 30 + (i-1)*60 deg, as in the paper.
/// Angles counter-clockwise from x_B seen from above,
/// hubs at the arm length l, z = 0, moment factor 1:
///   rotor      angle   position     spin
///   1         30 deg   front left   CCW (+1)
///   2         90 deg   left         CW (-1)
///   3        150 deg   rear left    CCW (+1)
///   4        210 deg   rear right   CW (-1)
///   5        270 deg   right        CCW (+1)
///   6        330 deg   front right  CW (-1)
/// Takes no params. @throws config::ConfigError at allocation.params if any are given.
std::unique_ptr<Geometry> make_hexa_x(const GeometryParams& params);

}  // namespace mavstack::allocation
