#pragma once
#include <memory>
#include <optional>

#include "mavstack/estimation/ekf_config.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::estimation {
/// Config of component "estimator": the keys of deploy/estimation/ekf.yaml, plus
struct EstimationNodeConfig {
  EkfConfig ekf;
  // ordered_inputs: the imu and pose readers get another process's samples in the order it wrote them
  // (one receive thread; Fast DDS data-sharing would run each reader on its own). Lockstep needs it, so
  // that a pose is fused before the next IMU sample's state whatever the load (deployments fly the same
  // flight); it costs ~40 us per IMU sample in a real-time multi-process loop (docs/BENCHMARKS.md).
  // Unset: as the process's clock needs (lockstep: ordered; real time: each reader on its own thread).
  std::optional<bool> ordered_inputs;
};
/// @throws config::ConfigError naming file, line and key.
EstimationNodeConfig load_estimation_node_config(const config::ConfigNode& node);

/// Component "estimator": DDS wrapper around PoseImuEkf (Sec. II-A).
///   reads:  imu (msg::ImuSample), pose (msg::PoseMeasurement, stamped with the time it was valid),
///           reset_request (msg::ResetRequest: for this instance's name or for all)
///   writes: vehicle_state (msg::VehicleState) once per IMU sample, stamped with it, and
///           vehicle_state_decimated: the first of them in each 20 ms of the stamps (slow readers)
/// The IMU reader propagates and publishes; the pose reader fuses (delayed poses at their own stamps);
/// both call the core under one mutex. In lockstep it answers each IMU stamp once and repeats that state
/// when the plant asks for the step again (runtime::StepResponder).
std::unique_ptr<runtime::Component> make_estimation_node(const runtime::ComponentContext& context,
                                                         const EstimationNodeConfig& config);
}  // namespace mavstack::estimation
