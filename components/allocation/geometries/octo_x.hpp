#pragma once

#include <memory>

#include "mavstack/allocation/geometry.hpp"

namespace mavstack::allocation {

/// 'octo_x': octocopter, X; rotor i at 22.5 + (i-1)*45 deg.
/// Angles counter-clockwise from x_B seen from above,
/// hubs at the arm length l, z = 0, moment factor 1:
///   rotor      angle   position     spin
///   1       22.5 deg   front left   CCW (+1)
///   2       67.5 deg   left front   CW (-1)
///   3      112.5 deg   left rear    CCW (+1)
///   4      157.5 deg   rear left    CW (-1)
///   5      202.5 deg   rear right   CCW (+1)
///   6      247.5 deg   right rear   CW (-1)
///   7      292.5 deg   right front  CCW (+1)
///   8      337.5 deg   front right  CW (-1)
/// Takes no params. @throws config::ConfigError at allocation.params if any are given.
std::unique_ptr<Geometry> make_octo_x(const GeometryParams& params);

}  // namespace mavstack::allocation
