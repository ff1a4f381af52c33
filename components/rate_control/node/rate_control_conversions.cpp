#include "rate_control_conversions.hpp"

#include "mavstack/common/eigen_arrays.hpp"

namespace mavstack::rate_control {
StampedRateCommand to_core(const msg::RateThrustCommand& command) {
  StampedRateCommand c;
  c.present = true;
  c.stamp_ns = command.header().stamp_ns();
  c.command.w_cmd_B = to_eigen(command.w_cmd_B());
  c.command.thrust = command.thrust_m_s2();
  return c;
}

EstimatorTerms estimator_terms(const msg::VehicleState& state) {
  EstimatorTerms t;
  t.present = (state.status_flags() & msg::STATE_INITIALIZING) == 0u;
  t.gyro_bias_B = to_eigen(state.gyro_bias_B());
  t.q_WB = to_quaternion(state.q_WB());
  return t;
}

Eigen::Vector3d corrected_rates(const msg::ImuSample& imu, const EstimatorTerms& terms) {
  const Eigen::Vector3d raw = to_eigen(imu.gyro_B());
  return terms.present ? Eigen::Vector3d(raw - terms.gyro_bias_B) : raw;
}

msg::AngularAccelThrust to_msg(const RateOutput& output, const msg::StampHeader& imu, bool fallback) {
  msg::AngularAccelThrust m;
  m.header().stamp_ns(imu.stamp_ns());
  m.header().sample_stamp_ns(imu.stamp_ns());
  m.w_dot_cmd_B(to_array<3>(output.w_dot_cmd_B));
  m.thrust_m_s2(output.thrust);
  m.status_flags(fallback ? msg::CONTROL_FALLBACK : 0u);
  return m;
}
}  // namespace mavstack::rate_control
