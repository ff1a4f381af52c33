// Sensor outputs: noise statistics against the configured densities, pose latency, eq. 19
// quantization, and bit-identical determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "mavstack/sim/plant.hpp"
#include "mavstack/sim/sensor_models.hpp"
#include "test_vehicle.hpp"

namespace mavstack::sim {
namespace {

using test::kMs;

// Sample mean and standard deviation per axis.
struct Moments {
  Eigen::Vector3d mean;
  Eigen::Vector3d std;
};

Moments moments(const std::vector<Eigen::Vector3d>& xs) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : xs) {
    sum += x;
  }
  const Eigen::Vector3d mean = sum / static_cast<double>(xs.size());
  Eigen::Vector3d squares = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : xs) {
    squares += (x - mean).cwiseAbs2();
  }
  return {mean, (squares / static_cast<double>(xs.size() - 1)).cwiseSqrt()};
}

// For N Gaussian samples the sample std has relative standard error 1/sqrt(2 (N - 1)) and the mean
// standard error sigma/sqrt(N); 5 standard errors makes a false failure ~1e-6 per check.
void expect_gaussian(const std::vector<Eigen::Vector3d>& xs, const Eigen::Vector3d& expected_mean,
                     double sigma, const char* what) {
  const double n = static_cast<double>(xs.size());
  const Moments m = moments(xs);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(m.std[i] / sigma, 1.0, 5.0 / std::sqrt(2.0 * (n - 1.0))) << what << " axis " << i;
    EXPECT_NEAR(m.mean[i], expected_mean[i], 5.0 * sigma / std::sqrt(n)) << what << " axis " << i;
  }
}

// Landed at rest (w = 0, f = +g z_B exactly): gyro and accelerometer noise has std
// density / sqrt(dt) at 1 kHz; 100 000 samples bound the std to +-1.1%.
TEST(PlantSensors, ImuWhiteNoiseMatchesDensity) {
  constexpr int kSamples = 100000;
  const PlantModel model = test::firefly_model();
  SimConfig config;  // ADIS16448-like defaults
  config.imu.gyro_random_walk = 0.0;
  config.imu.accel_random_walk = 0.0;
  Plant plant(model, config);
  std::vector<Eigen::Vector3d> gyro, accel;
  StepOutputs out;
  const RotorCommand idle = test::uniform_command(0.0, false);
  while (gyro.size() < static_cast<std::size_t>(kSamples)) {
    plant.step(kMs, idle, &out);
    for (const ImuSample& s : out.imu) {
      gyro.push_back(s.w_B);
      accel.push_back(s.f_B);
    }
  }
  const double dt = 1.0 / config.imu.rate_hz;
  expect_gaussian(gyro, Eigen::Vector3d::Zero(), config.imu.gyro_noise_density / std::sqrt(dt),
                  "gyro");
  expect_gaussian(accel, Eigen::Vector3d(0.0, 0.0, model.gravity_m_s2),
                  config.imu.accel_noise_density / std::sqrt(dt), "accel");
}

// Bias random walk: per-sample increments of the true bias have std K sqrt(dt).
TEST(PlantSensors, ImuBiasRandomWalkMatchesDensity) {
  constexpr int kSamples = 50000;
  const PlantModel model = test::firefly_model();
  const SimConfig config;
  Plant plant(model, config);
  std::vector<Eigen::Vector3d> gyro_steps, accel_steps;
  StepOutputs out;
  Eigen::Vector3d last_gyro = config.imu.gyro_initial_bias,
                  last_accel = config.imu.accel_initial_bias;
  while (gyro_steps.size() < static_cast<std::size_t>(kSamples)) {
    plant.step(kMs, test::uniform_command(0.0, false), &out);
    for (const GroundTruth& g : out.ground_truth) {
      gyro_steps.push_back(g.gyro_bias_B - last_gyro);
      accel_steps.push_back(g.accel_bias_B - last_accel);
      last_gyro = g.gyro_bias_B;
      last_accel = g.accel_bias_B;
    }
  }
  const double sqrt_dt = std::sqrt(1.0 / config.imu.rate_hz);
  expect_gaussian(gyro_steps, Eigen::Vector3d::Zero(), config.imu.gyro_random_walk * sqrt_dt,
                  "gyro bias");
  expect_gaussian(accel_steps, Eigen::Vector3d::Zero(), config.imu.accel_random_walk * sqrt_dt,
                  "accel bias");
}

// Pose at 20 Hz: position noise sigma 1 cm per axis, attitude noise 0.5 deg per body axis.
TEST(PlantSensors, PoseNoiseMatchesSigma) {
  constexpr int kSamples = 20000;  // 1000 s: std within +-3.5%
  const PlantModel model = test::firefly_model();
  SimConfig config;
  config.initial_position_W = Eigen::Vector3d(1.0, -2.0, 0.0);
  config.initial_yaw_deg = 40.0;
  Plant plant(model, config);
  const RigidBodyState truth = plant.state().body;  // landed: constant
  std::vector<Eigen::Vector3d> position_errors, attitude_errors;
  StepOutputs out;
  while (position_errors.size() < static_cast<std::size_t>(kSamples)) {
    plant.step(10 * kMs, test::uniform_command(0.0, false), &out);
    for (const PoseMeasurement& m : out.pose) {
      position_errors.push_back(m.p_W - truth.p_W);
      const Eigen::AngleAxisd delta(truth.q_WB.conjugate() * m.q_WB);  // body-frame error
      attitude_errors.push_back(delta.angle() * delta.axis() * 180.0 / test::kPi);
    }
  }
  expect_gaussian(position_errors, Eigen::Vector3d::Zero(), config.pose.position_sigma_m,
                  "position");
  expect_gaussian(attitude_errors, Eigen::Vector3d::Zero(), config.pose.attitude_sigma_deg,
                  "attitude (deg)");
}

// Pose outliers: with fraction f of 20,000 poses the count is binomial (5 sigma bound); each outlier is off
// by a distance in [min, max] (beyond the 1 cm noise by far), the others are the ordinary noise; the plant
// counts them. Fraction 0 gives none.
TEST(PlantSensors, PoseOutliersHaveTheirFractionAndSizes) {
  constexpr int kSamples = 20000;
  const PlantModel model = test::firefly_model();
  for (const double fraction : {0.0, 0.01, 0.2}) {
    SimConfig config;
    config.faults.pose_outliers = {fraction, 0.3, 1.0};
    Plant plant(model, config);
    const RigidBodyState truth = plant.state().body;  // landed
    int count = 0, outliers = 0;
    StepOutputs out;
    while (count < kSamples) {
      plant.step(10 * kMs, test::uniform_command(0.0, false), &out);
      for (const PoseMeasurement& m : out.pose) {
        ++count;
        const double d = (m.p_W - truth.p_W).norm();
        if (d > 0.2) {
          ++outliers;
          EXPECT_GE(d, 0.3 - 0.1) << fraction;  // the noise (1 cm per axis) moves it a little
          EXPECT_LE(d, 1.0 + 0.1) << fraction;
        }
      }
    }
    const double n = count, expected = fraction * n;
    EXPECT_NEAR(outliers, expected, 5.0 * std::sqrt(n * fraction * (1.0 - fraction)) + 0.5) << fraction;
    EXPECT_EQ(plant.status().pose_outliers, static_cast<std::uint64_t>(outliers)) << fraction;
  }
}

// A pose is stamped when it was valid and delivered `latency` later, holding the pose of its stamp.
TEST(PlantSensors, PoseLatencyDelaysDeliveryNotStamp) {
  const PlantModel model = test::firefly_model();
  SimConfig config = test::quiet_config();
  config.pose.latency_s = 0.03;
  config.initial_position_W = Eigen::Vector3d(0.0, 0.0, 100.0);
  Plant plant(model, config);
  std::vector<GroundTruth> truth;
  int delivered = 0;
  StepOutputs out;
  for (int k = 0; k < 1000; ++k) {
    plant.step(kMs, test::uniform_command(0.0, false), &out);  // falling: the pose changes
    truth.insert(truth.end(), out.ground_truth.begin(), out.ground_truth.end());
    for (const PoseMeasurement& m : out.pose) {
      EXPECT_EQ(m.delivered_ns, m.stamp_ns + 30 * kMs);
      EXPECT_EQ(m.delivered_ns, plant.time_ns());
      EXPECT_EQ(m.stamp_ns % (50 * kMs), 0u);
      const GroundTruth& at_stamp = truth[m.stamp_ns / kMs - 1];  // ground truth from t = 1 ms
      ASSERT_EQ(at_stamp.stamp_ns, m.stamp_ns);
      EXPECT_EQ(m.p_W, at_stamp.p_W);
      ++delivered;
    }
  }
  EXPECT_EQ(delivered, 19);  // stamps 50..950 ms; 1000 ms is still in flight
}

// Real-time callers pass measured elapsed time: whole substeps are integrated, the remainder is
// carried, and samples stay on their grid (every 1 ms, none lost or doubled) whatever dt is.
TEST(PlantSensors, UnevenStepsKeepSamplesOnGrid) {
  const PlantModel model = test::firefly_model();
  Plant plant(model, test::quiet_config());
  StepOutputs out;
  std::vector<std::uint64_t> stamps;
  const std::uint64_t steps_ns[] = {1100000,  900000, 1300000,
                                    16000000, 100000, 600000};  // incl. a 16 ms stall
  std::uint64_t elapsed = 0;
  for (int k = 0; k < 600; ++k) {
    const std::uint64_t dt = steps_ns[k % 6];
    elapsed += dt;
    plant.step(dt, test::uniform_command(0.0, false), &out);
    EXPECT_EQ(plant.time_ns(), elapsed / plant.substep_ns() * plant.substep_ns());
    for (const ImuSample& s : out.imu) {
      stamps.push_back(s.stamp_ns);
    }
  }
  ASSERT_EQ(stamps.size(), elapsed / kMs);
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    EXPECT_EQ(stamps[i], (i + 1) * kMs);
  }
}

// Eq. 19: units = clamp(round(n / c_m), 1, 200), c_m = 50.75 rpm = 5.3145 rad/s.
TEST(PlantSensors, RotorSpeedQuantizationFollowsEq19) {
  const double c_m = 50.75 / 60.0 * 2.0 * test::kPi;
  EXPECT_EQ(quantize_rotor_speed(0.0, c_m), 1);  // clamped up
  EXPECT_EQ(quantize_rotor_speed(-10.0, c_m), 1);
  EXPECT_EQ(quantize_rotor_speed(std::nan(""), c_m), 1);
  EXPECT_EQ(quantize_rotor_speed(2.49 * c_m, c_m), 2);
  EXPECT_EQ(quantize_rotor_speed(2.51 * c_m, c_m), 3);
  EXPECT_EQ(quantize_rotor_speed(100.0 * c_m, c_m), 100);
  EXPECT_EQ(quantize_rotor_speed(838.0, c_m), 158);  // n_max: 157.68
  EXPECT_EQ(quantize_rotor_speed(200.4 * c_m, c_m), 200);
  EXPECT_EQ(quantize_rotor_speed(1e6, c_m), 200);  // clamped down

  const PlantModel model = test::firefly_model();
  ASSERT_NEAR(model.rotor_speed_unit_rad_s, c_m, 1e-12);
  Plant plant(model, test::quiet_config());
  PlantState s = test::airborne_state(Eigen::Vector3d(0.0, 0.0, 10.0), 0.0);
  s.rotor_speed_rad_s << 0.0, 100.0, 300.0, 535.6, 700.0, 838.0;
  plant.set_state(s);
  StepOutputs out;
  plant.sample_initial(&out);
  ASSERT_EQ(out.rotor_speeds.size(), 1u);
  const RotorSpeedMeasurement& m = out.rotor_speeds[0];
  const int expected[] = {1, 19, 56, 101, 132, 158};  // round(n / 5.3145)
  for (int i = 0; i < test::kHexaRotors; ++i) {
    EXPECT_EQ(m.units[i], expected[i]) << "rotor " << i;
    EXPECT_DOUBLE_EQ(m.speed_rad_s[i], expected[i] * c_m);
  }
}

// Everything a run emits, flattened to bytes for a bit-for-bit comparison.
std::vector<unsigned char> record(std::uint64_t seed) {
  const PlantModel model = test::firefly_model();
  SimConfig config;  // all noise at defaults
  config.seed = seed;
  config.wind.mean_W = Eigen::Vector3d(1.5, -0.5, 0.0);
  config.wind.gusts.enabled = true;
  config.pose.latency_s = 0.02;
  config.faults.rotor_losses.push_back({2.0, 3, 0.5});
  config.faults.pose_dropouts.push_back({1.0, 0.3});
  config.faults.imu_spikes.push_back(
      {1.5, Eigen::Vector3d(5.0, 0.0, 0.0), Eigen::Vector3d::Zero()});
  Plant plant(model, config);
  std::vector<unsigned char> bytes;
  const auto append = [&bytes](const auto& value) {
    const auto* p = reinterpret_cast<const unsigned char*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(value));
  };
  const auto append_all = [&](const StepOutputs& out) {
    for (const ImuSample& s : out.imu) {
      append(s.stamp_ns);
      append(s.w_B);
      append(s.f_B);
    }
    for (const PoseMeasurement& m : out.pose) {
      append(m.stamp_ns);
      append(m.delivered_ns);
      append(m.p_W);
      append(m.q_WB.coeffs());
    }
    for (const RotorSpeedMeasurement& m : out.rotor_speeds) {
      append(m.stamp_ns);
      append(m.units);
      for (int i = 0; i < test::kHexaRotors; ++i) {
        append(m.speed_rad_s[i]);
      }
    }
    for (const FaultEvent& f : out.faults) {
      append(f.stamp_ns);
      append(f.kind);
      append(f.rotor_index);
    }
    for (const GroundTruth& g : out.ground_truth) {
      append(g.p_W);
      append(g.v_W);
      append(g.a_W);
      append(g.q_WB.coeffs());
      append(g.w_B);
      append(g.stamp_ns);
      append(g.wind_W);
      append(g.gyro_bias_B);
      append(g.accel_bias_B);
      append(g.landed);
      append(g.pose_dropout);
      for (int i = 0; i < test::kHexaRotors; ++i) {
        append(g.rotor_speed_rad_s[i]);
      }
    }
  };
  StepOutputs out;
  plant.sample_initial(&out);
  append_all(out);
  const double n_h = test::hover_speed(model);
  RotorCommand command = test::uniform_command(n_h);
  for (int k = 0; k < 3000; ++k) {
    for (int i = 0; i < test::kHexaRotors; ++i) {  // deterministic, varying input
      command.speed_rad_s[i] = 1.08 * n_h + 30.0 * std::sin(0.01 * k + i);
    }
    plant.step(kMs, command, &out);
    append_all(out);
  }
  return bytes;
}

// Same seed and inputs: identical bytes. Another seed: different bytes (the check can fail).
TEST(PlantSensors, SameSeedGivesBitIdenticalOutputs) {
  const std::vector<unsigned char> a = record(42), b = record(42), c = record(43);
  ASSERT_GT(a.size(), 100000u);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size()), 0);
  ASSERT_EQ(a.size(), c.size());
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size()), 0);
}

}  // namespace
}  // namespace mavstack::sim
