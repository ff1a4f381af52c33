#pragma once
// Message <-> core conversions of the rate loop node (DDS-free, tested on their own).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/rate_control/command_watchdog.hpp"

namespace mavstack::rate_control {
/// The outer loop's command with its stamp (the state it answered).
StampedRateCommand to_core(const msg::RateThrustCommand& command);

/// What the rate loop takes from the estimator: gyro bias and attitude (for the levelling fallback).
struct EstimatorTerms {
  bool present{false};
  Eigen::Vector3d gyro_bias_B{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};
};
EstimatorTerms estimator_terms(const msg::VehicleState& state);

/// Bias-corrected body rates: raw gyro minus the estimator's bias (zero bias until one is known).
Eigen::Vector3d corrected_rates(const msg::ImuSample& imu, const EstimatorTerms& terms);

/// u_i for the allocator, stamped with the IMU sample it was computed on; fallback flagged.
msg::AngularAccelThrust to_msg(const RateOutput& output, const msg::StampHeader& imu, bool fallback);
}  // namespace mavstack::rate_control
