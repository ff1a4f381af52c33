#pragma once
// Plant core outputs -> messages, and RotorCommand -> core command (DDS-free, tested on their own).
#include <cstdint>
#include <optional>
#include <vector>

#include "mavstack/allocation/geometry.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/sim/plant.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::sim {
/// The rotor layout for the physics, from the same geometry plugin the allocator uses: positions in
/// units of the arm length scaled by l, spins, and k_m times the rotor's moment factor.
std::vector<vehicle::RotorDescription> rotors_from_geometry(const allocation::Geometry& geometry,
                                                            const vehicle::VehicleDescription& vehicle);

msg::ImuSample to_msg(const ImuSample& imu);
/// Covariance from the configured sigmas: position (m) then attitude error (rad), diagonal.
msg::PoseMeasurement to_msg(const PoseMeasurement& pose, const PoseSensorConfig& sensor);
msg::RotorSpeeds to_msg(const RotorSpeedMeasurement& speeds, double speed_unit_rad_s);
msg::GroundTruth to_msg(const GroundTruth& truth, int rotor_count);

/// A message command for a plant with `rotor_count` rotors; a wrong rotor count gives nullopt.
std::optional<RotorCommand> to_core(const msg::RotorCommand& command, int rotor_count);
}  // namespace mavstack::sim
