#include "mavstack/rate_control/command_watchdog.hpp"

#include <cmath>

namespace mavstack::rate_control {

CommandWatchdog::CommandWatchdog(const RateControllerConfig& config)
    : timeout_ns_(0),
      fallback_thrust_(config.fallback_thrust),
      level_gain_(config.fallback_level_gain),
      max_rate_(config.fallback_max_rate) {
  validate(config);
  timeout_ns_ = static_cast<std::uint64_t>(std::llround(config.command_timeout_s * 1e9));
}

CommandStatus CommandWatchdog::classify(const StampedRateCommand& latest, std::uint64_t imu_stamp_ns) const {
  if (!latest.present) return CommandStatus::kNone;
  if (!latest.command.w_cmd_B.allFinite() || !std::isfinite(latest.command.thrust)) return CommandStatus::kNotFinite;
  if (imu_stamp_ns >= latest.stamp_ns) {
    return imu_stamp_ns - latest.stamp_ns > timeout_ns_ ? CommandStatus::kStale : CommandStatus::kFresh;
  }
  return latest.stamp_ns - imu_stamp_ns > timeout_ns_ ? CommandStatus::kFromFuture : CommandStatus::kFresh;
}

CommandSelection CommandWatchdog::fallback(CommandStatus status, const Eigen::Quaterniond* q_WB) const {
  CommandSelection s;
  s.status = status;
  s.command.thrust = fallback_thrust_;
  if (q_WB != nullptr && q_WB->coeffs().allFinite() && q_WB->coeffs().squaredNorm() > 0.25) {
    // z_W seen from B; a rotation about e_z x z_W_B turns z_B toward z_W.
    const Eigen::Vector3d z_W_B = q_WB->normalized().toRotationMatrix().row(2).transpose();
    Eigen::Vector3d w(-z_W_B.y(), z_W_B.x(), 0.0);
    w *= level_gain_;
    const double n = w.norm();
    if (n > max_rate_) w *= max_rate_ / n;
    s.command.w_cmd_B = w;
  }
  return s;
}

CommandSelection CommandWatchdog::select(const StampedRateCommand& latest, std::uint64_t imu_stamp_ns) const {
  const CommandStatus status = classify(latest, imu_stamp_ns);
  if (status != CommandStatus::kFresh) return fallback(status, nullptr);
  CommandSelection s;
  s.command = latest.command;
  return s;
}

CommandSelection CommandWatchdog::select(const StampedRateCommand& latest, std::uint64_t imu_stamp_ns,
                                         const Eigen::Quaterniond& q_WB) const {
  const CommandStatus status = classify(latest, imu_stamp_ns);
  if (status != CommandStatus::kFresh) return fallback(status, &q_WB);
  CommandSelection s;
  s.command = latest.command;
  return s;
}

}  // namespace mavstack::rate_control
