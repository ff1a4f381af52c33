#pragma once
// Messages -> SysidEstimator inputs (DDS-free, tested on their own).
#include <optional>

#include "mavstack/msg/sensors.h"
#include "mavstack/sysid/sysid_estimator.hpp"

namespace mavstack::sysid {
/// Measured speeds in rad/s: speed_raw * speed_unit_rad_s (Eq. 19; the raw units are what the
/// vehicle reports, speed_rad_s is derived). nullopt if rotor_count is not 1..8 or the unit not > 0.
std::optional<RotorVector> to_core(const msg::RotorSpeeds& speeds);
}  // namespace mavstack::sysid
