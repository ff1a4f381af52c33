#pragma once
// Message <-> core conversions of the position controller node (DDS-free, tested on their own).
#include <cstdint>

#include "mavstack/msg/control.h"
#include "mavstack/msg/state.h"
#include "mavstack/position_control/inversion_controller.hpp"

namespace mavstack::position_control {
/// The estimator's VehicleState as the controller's input; invalid while the filter initializes.
ControllerState to_core(const msg::VehicleState& state);
/// The command for the rate loop, stamped with the state it answers.
msg::RateThrustCommand to_msg(const PositionCommand& command, const msg::StampHeader& input);
/// The reference of one update with the estimate it used, stamped like the command.
msg::ControllerReference to_reference_msg(const PositionCommand& command, const ControllerState& state,
                                          const msg::StampHeader& input, std::uint64_t trajectory_id);
/// CommandFlag bits -> msg::CONTROL_* bits.
std::uint32_t to_msg_flags(std::uint32_t flags);
}  // namespace mavstack::position_control
