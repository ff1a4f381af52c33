#pragma once
#include <memory>

#include "mavstack/position_control/inversion_controller_config.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::position_control {
/// Component "position_controller": DDS wrapper around InversionController.
///   reads:  vehicle_state (msg::VehicleState), trajectory (msg::Trajectory, latched)
///   writes: rate_thrust_command (msg::RateThrustCommand)
/// One update per vehicle_state sample, on that reader's thread (the only caller of the core); the
/// trajectory reader hands a validated trajectory over through a slot. A malformed trajectory message
/// is logged and ignored: the active one keeps flying. Config: the keys of deploy/control/position_control.yaml.
std::unique_ptr<runtime::Component> make_position_control_node(const runtime::ComponentContext& context,
                                                               const InversionControllerConfig& config);
}  // namespace mavstack::position_control
