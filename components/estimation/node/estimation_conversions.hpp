#pragma once
// Messages <-> EKF core (DDS-free, tested on their own).
#include "mavstack/estimation/ekf.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"

namespace mavstack::estimation {
ImuInput to_core(const msg::ImuSample& imu);
/// The pose's covariance is used when it is finite and positive on the diagonal, else the configured one.
PoseInput to_core(const msg::PoseMeasurement& pose);
/// VehicleState at the estimate's stamp; `imu` is the sample it was propagated to.
msg::VehicleState to_msg(const StateEstimate& estimate, const msg::StampHeader& imu);
}  // namespace mavstack::estimation
