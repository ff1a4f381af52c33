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

msg::RateThrustCommand to_msg(const PositionCommand& command, const msg::StampHeader& input) {
  msg::RateThrustCommand m;
  m.header().stamp_ns(input.stamp_ns());
  m.header().sample_stamp_ns(input.sample_stamp_ns() != 0 ? input.sample_stamp_ns() : input.stamp_ns());
  m.w_cmd_B(to_array<3>(command.w_cmd_B));
  m.thrust_m_s2(command.thrust);
  m.status_flags(to_msg_flags(command.flags));
  return m;
}
}  // namespace mavstack::position_control
