#pragma once
// IMU spikes (a glitch of one or a few samples: a bus error, an electrical transient): a sample whose gyro
// or specific force steps away from the last accepted one further than the vehicle can move between two
// samples is replaced by that last accepted sample. A step that persists for more than max_held samples
// is real (an impact, a new vibration level) and is followed. Pure, no allocation; one per IMU stream.
#include <Eigen/Core>
#include <cstdint>

namespace mavstack {

struct ImuSpikeConfig {
  // Per sample (at 1 kHz). The FireFly's largest angular acceleration, ~300 rad/s^2, moves the gyro by
  // 0.3 rad/s per ms, its motors' time constant the specific force by ~1 m/s^2 per ms; the white noise
  // of the ADIS16448 is 0.004 rad/s and 0.07 m/s^2. Vibration on a real airframe can reach several m/s^2.
  double max_gyro_step_rad_s{1.0};
  double max_accel_step_m_s2{30.0};
  int max_held{5};  // consecutive samples replaced at most, >= 0
};

class ImuSpikeFilter {
 public:
  explicit ImuSpikeFilter(const ImuSpikeConfig& config = {}) : config_(config) {}

  /// Filters one sample in place: true if it was a spike and now holds the last accepted values.
  bool filter(Eigen::Vector3d* gyro_B, Eigen::Vector3d* accel_B) {
    if (has_last_ && held_ < config_.max_held &&
        ((*gyro_B - gyro_B_).norm() > config_.max_gyro_step_rad_s ||
         (*accel_B - accel_B_).norm() > config_.max_accel_step_m_s2)) {
      ++held_;
      ++spikes_;
      *gyro_B = gyro_B_;
      *accel_B = accel_B_;
      return true;
    }
    has_last_ = true;
    held_ = 0;
    gyro_B_ = *gyro_B;
    accel_B_ = *accel_B;
    return false;
  }
  /// Forgets the last sample (a reset, a new timeline). The count stays.
  void reset() {
    has_last_ = false;
    held_ = 0;
  }
  std::uint64_t spikes() const { return spikes_; }

 private:
  ImuSpikeConfig config_;
  bool has_last_{false};
  int held_{0};
  std::uint64_t spikes_{0};
  Eigen::Vector3d gyro_B_{Eigen::Vector3d::Zero()}, accel_B_{Eigen::Vector3d::Zero()};
};
}  // namespace mavstack
