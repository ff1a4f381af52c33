#include "position_control_conversions.hpp"

#include "mavstack/common/eigen_arrays.hpp"

namespace mavstack::position_control {
ControllerState to_core(const msg::VehicleState& state) {
  ControllerState s;
  s.stamp_ns = state.header().stamp_ns();
  s.p_W = to_eigen(state.p_W());
  s.v_W = to_eigen(state.v_W());
  s.a_W = to_eigen(state.a_W());
  s.q_WB = to_quaternion(state.q_WB());
  s.valid = (state.status_flags() & msg::STATE_INITIALIZING) == 0u;
  return s;
}

std::uint32_t to_msg_flags(std::uint32_t flags) {
  std::uint32_t out = 0;
  if ((flags & kFallback) != 0u) out |= msg::CONTROL_FALLBACK;
  if ((flags & (kThrustLimited | kRateLimited)) != 0u) out |= msg::CONTROL_THRUST_LIMITED;
  if ((flags & kNoTrajectory) != 0u) out |= msg::CONTROL_NO_TRAJECTORY;
  return out;
}

namespace {
msg::StampHeader answer_header(const msg::StampHeader& input) {
  msg::StampHeader h;
  h.stamp_ns(input.stamp_ns());
  h.sample_stamp_ns(input.sample_stamp_ns() != 0 ? input.sample_stamp_ns() : input.stamp_ns());
  return h;
}
}  // namespace

msg::ControllerReference to_reference_msg(const PositionCommand& command, const ControllerState& state,
                                          const msg::StampHeader& input, std::uint64_t trajectory_id) {
  msg::ControllerReference m;
  m.header(answer_header(input));
  m.trajectory_id(trajectory_id);
  m.p_ref_W(to_array<3>(command.p_ref_W));
  m.v_ref_W(to_array<3>(command.v_ref_W));
  m.a_ref_W(to_array<3>(command.a_ref_W));
  m.j_ref_W(to_array<3>(command.j_ref_W));
  m.yaw_ref(command.yaw_ref);
  m.yaw_rate_ref(command.yaw_rate_ref);
  m.p_est_W(to_array<3>(state.p_W));
  m.status_flags(to_msg_flags(command.flags));
  return m;
}

msg::RateThrustCommand to_msg(const PositionCommand& command, const msg::StampHeader& input) {
  msg::RateThrustCommand m;
  m.header(answer_header(input));
  m.w_cmd_B(to_array<3>(command.w_cmd_B));
  m.thrust_m_s2(command.thrust);
  m.status_flags(to_msg_flags(command.flags));
  return m;
}
}  // namespace mavstack::position_control
