#pragma once

#include <memory>

#include "mavstack/allocation/geometry.hpp"

namespace mavstack::allocation {

/// 'generic': the rotors listed in the vehicle file's allocation.rotors, numbered from 1 in file
/// order, with their own spins:
///   allocation.rotors: [{position: [x, y, z] (m, body frame B), spin: +1 CCW / -1 CW,
///                        moment_constant: k_m of this rotor (m, optional)}]
/// Positions are divided by the vehicle's arm length l (Eq. 15 uses y_i / l and -x_i / l); the
/// moment factor is the rotor's k_m over rotor.moment_constant (1 if not given). Takes no params.
/// @throws config::ConfigError at allocation.rotors if there are none, allocation.params if any.
std::unique_ptr<Geometry> make_generic(const GeometryParams& params);

}  // namespace mavstack::allocation
