#pragma once
#include <memory>

#include "mavstack/estimation/ekf_config.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::estimation {
/// Component "estimator": DDS wrapper around PoseImuEkf (Sec. II-A).
///   reads:  imu (msg::ImuSample), pose (msg::PoseMeasurement, stamped with the time it was valid),
///           reset_request (msg::ResetRequest: for this instance's name or for all)
///   writes: vehicle_state (msg::VehicleState) once per IMU sample, stamped with it
/// The IMU reader propagates and publishes; the pose reader fuses (delayed poses at their own stamps);
/// both call the core under one mutex. Config: the keys of deploy/estimation/ekf.yaml.
std::unique_ptr<runtime::Component> make_estimation_node(const runtime::ComponentContext& context,
                                                         const EkfConfig& config);
}  // namespace mavstack::estimation
