#pragma once
// Staleness of the rate command: which command the rate loop flies at an IMU sample. Pure C++/Eigen.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "mavstack/rate_control/rate_controller.hpp"
#include "mavstack/rate_control/rate_controller_config.hpp"

namespace mavstack::rate_control {

/// A rate command with the stamp of the state it was computed from (RateCommand.sample_stamp_ns).
struct StampedRateCommand {
  bool present{false};        // false until the first command arrives
  std::uint64_t stamp_ns{0};
  RateCommand command;
};

enum class CommandStatus {
  kFresh,        // the latest command is used as is
  kNone,         // no command yet
  kStale,        // older than command_timeout_s at the IMU stamp
  kFromFuture,   // stamped more than command_timeout_s after the IMU stamp: clock fault
  kNotFinite,    // a field is NaN or infinite
};

struct CommandSelection {
  RateCommand command;
  CommandStatus status{CommandStatus::kFresh};
  bool fallback() const { return status != CommandStatus::kFresh; }
};

/// Picks the command to fly at an IMU sample. Fallback (status != kFresh): thrust =
/// fallback_thrust (hover, g) and, if the attitude is known and finite, roll/pitch rates
/// fallback_level_gain * (e_z x R_WB^T e_z) that turn z_B toward z_W (magnitude capped at
/// fallback_max_rate), w_z = 0; without an attitude, zero rates (hold the attitude).
/// The age is imu_stamp_ns - command stamp; a command stamped up to command_timeout_s in the
/// future (clocks of two processes) is accepted.
class CommandWatchdog {
 public:
  /// @throws std::invalid_argument if the config is invalid (see validate()).
  explicit CommandWatchdog(const RateControllerConfig& config);

  CommandSelection select(const StampedRateCommand& latest, std::uint64_t imu_stamp_ns) const;
  CommandSelection select(const StampedRateCommand& latest, std::uint64_t imu_stamp_ns,
                          const Eigen::Quaterniond& q_WB) const;

 private:
  CommandStatus classify(const StampedRateCommand& latest, std::uint64_t imu_stamp_ns) const;
  CommandSelection fallback(CommandStatus status, const Eigen::Quaterniond* q_WB) const;

  std::uint64_t timeout_ns_;
  double fallback_thrust_;
  double level_gain_;
  double max_rate_;
};

}  // namespace mavstack::rate_control
