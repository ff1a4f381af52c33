#pragma once
#include <memory>
#include <optional>
#include <string>

#include "mavstack/rate_control/rate_controller_config.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::rate_control {
/// When the rate loop computes.
enum class RateTrigger {
  kImu,      // on every IMU sample, with the latest command (real time: the loop runs at the IMU rate)
  kCommand,  // on the command answering an IMU sample, with that sample (lockstep: deterministic, the
             // outer loop's command of step k meets step k's gyro); a stale command falls back on the IMU
};

/// Config of component "rate_controller": controller (the keys of deploy/control/rate_control.yaml,
/// inline) or controller_file (path), and trigger (imu | command; unset: as the process's clock needs,
/// command in lockstep, imu in real time; set it only for the serial-chain latency benchmark).
struct RateControlNodeConfig {
  RateControllerConfig controller;
  std::optional<RateTrigger> trigger;
  std::string command_suffix;  // reads rate_thrust_command + this (e.g. "/excited" behind the excitation)
};
RateControlNodeConfig load_rate_control_node_config(const config::ConfigNode& node);

/// Component "rate_controller": DDS wrapper around RateController and CommandWatchdog.
///   reads:  imu (msg::ImuSample), rate_thrust_command (msg::RateThrustCommand),
///           vehicle_state (msg::VehicleState: gyro bias and attitude)
///   writes: angular_accel_thrust (msg::AngularAccelThrust), stamped with the IMU sample used
/// A stale, missing or non-finite command gives the watchdog's fallback (levelling, hover thrust),
/// flagged CONTROL_FALLBACK. The core is called under one mutex (readers run on their own threads).
/// Each IMU stamp is answered once (runtime::StepResponder). Command trigger: a lockstep final call
/// answers with the fallback when the outer loop or the estimator has no live writer, a last call always.
std::unique_ptr<runtime::Component> make_rate_control_node(const runtime::ComponentContext& context,
                                                           const RateControlNodeConfig& config);
}  // namespace mavstack::rate_control
