#pragma once
// Sensor helpers shared by the plant and its tests.

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace mavstack::sim {

constexpr int kRotorSpeedUnitMin = 1;  // FireFly rotor speed readings are integers 1..200
constexpr int kRotorSpeedUnitMax = 200;

/// Eq. 19: the FireFly reports rotor speeds as integers clamp(round(n / c_m), 1, 200), with
/// c_m = c_rpm / 60 * 2 pi (rad/s per unit). Rounds half away from zero; NaN reads as 1.
int quantize_rotor_speed(double speed_rad_s, double unit_rad_s);

/// Generator for noise source `index` of a run seeded with `seed`: splitmix64 of both, so sources
/// are decorrelated and adding a source does not change the others' streams.
std::mt19937_64 make_noise_generator(std::uint64_t seed, std::uint64_t index);

/// Three independent N(0, 1) draws.
inline Eigen::Vector3d normal3(std::mt19937_64& rng, std::normal_distribution<double>& normal) {
  const double x = normal(rng);
  const double y = normal(rng);
  const double z = normal(rng);
  return {x, y, z};  // named draws: argument evaluation order is unspecified
}

}  // namespace mavstack::sim
