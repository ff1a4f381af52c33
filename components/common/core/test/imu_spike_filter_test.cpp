// ImuSpikeFilter: a one-sample glitch is replaced by the last accepted sample; ordinary motion, noise and a
// step that persists are not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mavstack/common/imu_spike_filter.hpp"

namespace mavstack {
namespace {

// The ADIS16448's white noise on a 10 Hz roll oscillation of 5 rad/s (314 rad/s^2 at most, beyond the
// FireFly), and a thrust oscillation of +-5 m/s^2 at 10 Hz: nothing is replaced.
TEST(ImuSpikeFilter, NoiseAndTheFastestMotionPass) {
  ImuSpikeFilter f;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gyro_noise(0.0, 0.0036), accel_noise(0.0, 0.071);
  for (int k = 0; k < 10000; ++k) {
    const double phase = 2.0 * 3.14159265358979 * 10.0 * k * 1e-3;
    Eigen::Vector3d gyro(5.0 * std::sin(phase) + gyro_noise(rng), gyro_noise(rng), gyro_noise(rng));
    Eigen::Vector3d accel(accel_noise(rng), accel_noise(rng), 9.81 + 5.0 * std::sin(phase) + accel_noise(rng));
    const Eigen::Vector3d g0 = gyro, a0 = accel;
    ASSERT_FALSE(f.filter(&gyro, &accel)) << k;
    ASSERT_EQ(gyro, g0);
    ASSERT_EQ(accel, a0);
  }
  EXPECT_EQ(f.spikes(), 0u);
}

// A spike of one sample is held at the previous values; the next ordinary sample passes.
TEST(ImuSpikeFilter, AOneSampleSpikeIsReplacedByTheLastSample) {
  ImuSpikeFilter f;
  Eigen::Vector3d gyro(0.1, 0.0, 0.0), accel(0.0, 0.0, 9.81);
  EXPECT_FALSE(f.filter(&gyro, &accel));
  Eigen::Vector3d spike_gyro(3.1, -3.0, 2.0), spike_accel(40.0, -40.0, 69.81);
  EXPECT_TRUE(f.filter(&spike_gyro, &spike_accel));
  EXPECT_EQ(spike_gyro, Eigen::Vector3d(0.1, 0.0, 0.0));
  EXPECT_EQ(spike_accel, Eigen::Vector3d(0.0, 0.0, 9.81));
  Eigen::Vector3d accel_only_gyro(0.1, 0.0, 0.0), accel_only(0.0, 0.0, 60.0);  // an accelerometer spike alone
  EXPECT_TRUE(f.filter(&accel_only_gyro, &accel_only));
  Eigen::Vector3d next_gyro(0.11, 0.0, 0.0), next_accel(0.0, 0.0, 9.8);
  EXPECT_FALSE(f.filter(&next_gyro, &next_accel));
  EXPECT_EQ(next_gyro, Eigen::Vector3d(0.11, 0.0, 0.0));
  EXPECT_EQ(f.spikes(), 2u);
}

// A step that lasts longer than max_held samples is real: after max_held replaced samples it is followed.
// After reset() the next sample is the first again.
TEST(ImuSpikeFilter, APersistentStepIsFollowedAfterMaxHeld) {
  ImuSpikeConfig config;
  config.max_held = 3;
  ImuSpikeFilter f(config);
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero(), accel(0.0, 0.0, 9.81);
  f.filter(&gyro, &accel);
  int held = 0;
  for (int k = 0; k < 10; ++k) {
    Eigen::Vector3d g(5.0, 0.0, 0.0), a(0.0, 0.0, 9.81);
    held += f.filter(&g, &a);
  }
  EXPECT_EQ(held, 3);
  f.reset();
  Eigen::Vector3d g(-5.0, 0.0, 0.0), a(0.0, 0.0, 9.81);
  EXPECT_FALSE(f.filter(&g, &a));
}
}  // namespace
}  // namespace mavstack
