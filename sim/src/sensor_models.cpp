#include "mavstack/sim/sensor_models.hpp"

#include <cmath>

namespace mavstack::sim {

int quantize_rotor_speed(double speed_rad_s, double unit_rad_s) {
  const double units = std::round(speed_rad_s / unit_rad_s);  // eq. 19; halves away from zero
  if (!(units >= kRotorSpeedUnitMin)) {                       // also NaN
    return kRotorSpeedUnitMin;
  }
  if (units > kRotorSpeedUnitMax) {
    return kRotorSpeedUnitMax;
  }
  return static_cast<int>(units);
}

std::mt19937_64 make_noise_generator(std::uint64_t seed, std::uint64_t index) {
  // std::seed_seq's mixing is specified exactly by the standard: the streams are portable.
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(index),
                         static_cast<std::uint32_t>(index >> 32)};
  return std::mt19937_64(sequence);
}

}  // namespace mavstack::sim
