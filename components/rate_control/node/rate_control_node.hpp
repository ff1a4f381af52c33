#pragma once
#include <memory>

#include "mavstack/rate_control/rate_controller_config.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::rate_control {
/// Component "rate_controller": DDS wrapper around RateController and CommandWatchdog.
///   reads:  imu (msg::ImuSample), rate_thrust_command (msg::RateThrustCommand),
///           vehicle_state (msg::VehicleState: gyro bias and attitude)
///   writes: angular_accel_thrust (msg::AngularAccelThrust)
/// One update per IMU sample, on the imu reader's thread (the only caller of the core), with the latest
/// command; a stale, missing or non-finite command gives the watchdog's fallback (levelling, hover
/// thrust), flagged CONTROL_FALLBACK. Config: the keys of deploy/control/rate_control.yaml.
std::unique_ptr<runtime::Component> make_rate_control_node(const runtime::ComponentContext& context,
                                                           const RateControllerConfig& config);
}  // namespace mavstack::rate_control
