#pragma once
// Message <-> core conversions of the allocator node (DDS-free, tested on their own).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "mavstack/allocation/allocator.hpp"
#include "mavstack/msg/control.h"

namespace mavstack::allocation {
/// u_i = [dw/dt_x, dw/dt_y, dw/dt_z, T] of Eq. 15.
Eigen::Vector4d to_core(const msg::AngularAccelThrust& input);
/// The failed-rotor set for a vehicle with `rotor_count` rotors, or why it does not fit.
std::optional<std::vector<bool>> failed_set(const msg::RotorFailureSet& message, int rotor_count, std::string* why);
/// Rotor speeds with the input's stamps; CONTROL_SATURATED when the request was modified, the input's
/// CONTROL_FALLBACK passed on.
msg::RotorCommand to_msg(const AllocationResult& result, int rotor_count, const msg::AngularAccelThrust& input);
}  // namespace mavstack::allocation
