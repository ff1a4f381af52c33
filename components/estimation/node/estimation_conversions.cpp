#include "estimation_conversions.hpp"

#include <cmath>

#include "mavstack/common/eigen_arrays.hpp"

namespace mavstack::estimation {
ImuInput to_core(const msg::ImuSample& imu) {
  ImuInput in;
  in.stamp_ns = imu.header().stamp_ns();
  in.w_B = to_eigen(imu.gyro_B());
  in.f_B = to_eigen(imu.accel_B());
  in.seq = imu.header().seq();
  return in;
}

PoseInput to_core(const msg::PoseMeasurement& pose) {
  PoseInput in;
  in.stamp_ns = pose.header().stamp_ns();
  in.seq = pose.header().seq();
  in.p_W = to_eigen(pose.p_W());
  in.q_WS = to_quaternion(pose.q_WB());
  Eigen::Matrix<double, 6, 6> c = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(pose.covariance().data());
  in.has_covariance = c.allFinite() && (c.diagonal().array() > 0.0).all();
  if (in.has_covariance) in.covariance = c;
  return in;
}

msg::VehicleState to_msg(const StateEstimate& e, const msg::StampHeader& imu) {
  msg::VehicleState m;
  m.header().stamp_ns(e.stamp_ns);
  m.header().sample_stamp_ns(imu.stamp_ns());
  m.p_W(to_array<3>(e.p_W));
  m.v_W(to_array<3>(e.v_W));
  m.q_WB(to_array(e.q_WB));
  m.w_B(to_array<3>(e.w_B));
  m.a_W(to_array<3>(e.a_W));
  m.gyro_bias_B(to_array<3>(e.b_w_B));
  m.accel_bias_B(to_array<3>(e.b_a_B));
  for (int i = 0; i < 15; ++i) m.covariance_diag()[static_cast<std::size_t>(i)] = e.variance[i];
  std::uint32_t flags = 0;
  switch (e.mode) {
    case EstimatorMode::kInitializing: flags |= msg::STATE_INITIALIZING; break;
    case EstimatorMode::kOk: flags |= msg::STATE_OK; break;
    case EstimatorMode::kDegraded: flags |= msg::STATE_DEGRADED; break;
  }
  if (e.outlier_rejected) flags |= msg::STATE_OUTLIER_REJECTED;
  if (e.reset) flags |= msg::STATE_RESET;
  m.status_flags(flags);
  return m;
}
}  // namespace mavstack::estimation
