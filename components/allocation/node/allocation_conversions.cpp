#include "allocation_conversions.hpp"

namespace mavstack::allocation {
Eigen::Vector4d to_core(const msg::AngularAccelThrust& input) {
  return Eigen::Vector4d(input.w_dot_cmd_B()[0], input.w_dot_cmd_B()[1], input.w_dot_cmd_B()[2], input.thrust_m_s2());
}

std::optional<std::vector<bool>> failed_set(const msg::RotorFailureSet& message, int rotor_count, std::string* why) {
  if (message.rotor_count() != rotor_count) {
    *why = "rotor_count " + std::to_string(message.rotor_count()) + " does not match the vehicle's " +
           std::to_string(rotor_count);
    return std::nullopt;
  }
  std::vector<bool> failed(static_cast<std::size_t>(rotor_count));
  for (int i = 0; i < rotor_count; ++i) failed[static_cast<std::size_t>(i)] = message.failed()[static_cast<std::size_t>(i)];
  return failed;
}

msg::RotorCommand to_msg(const AllocationResult& result, int rotor_count, const msg::AngularAccelThrust& input) {
  msg::RotorCommand m;
  m.header().stamp_ns(input.header().stamp_ns());
  m.header().sample_stamp_ns(input.header().sample_stamp_ns());
  m.rotor_count(static_cast<std::uint16_t>(rotor_count));
  for (int i = 0; i < rotor_count; ++i) m.speed_rad_s()[static_cast<std::size_t>(i)] = result.rotor_speeds_rad_s[i];
  std::uint32_t flags = input.status_flags() & msg::CONTROL_FALLBACK;
  if (result.saturated) flags |= msg::CONTROL_SATURATED;
  m.status_flags(flags);
  m.attainable_axes(result.attainable_axes);
  return m;
}
}  // namespace mavstack::allocation
