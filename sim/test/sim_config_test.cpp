#include "mavstack/sim/sim_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "mavstack/config/config_node.hpp"
#include "mavstack/sim/plant.hpp"
#include "test_vehicle.hpp"

namespace mavstack::sim {
namespace {

using config::ConfigError;
using config::ConfigNode;

SimConfig load(const std::string& text) {
  return load_sim_config(ConfigNode::load_string(text, "s.yaml"));
}

// Loading `text` fails at `key_path` with a reason containing `reason_part`.
void expect_error(const std::string& text, const std::string& key_path,
                  const std::string& reason_part) {
  try {
    load(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), key_path) << e.what();
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.yaml:"), std::string::npos) << e.what();
  }
}

// The shipped default.yaml spells out the struct defaults, and it is the paper's test setup.
TEST(SimConfig, DefaultFileEqualsStructDefaults) {
  const SimConfig file = load_sim_file(test::deploy_path("sim/default.yaml"));
  const SimConfig code;
  EXPECT_EQ(file.seed, code.seed);
  EXPECT_EQ(file.step_s, code.step_s);
  EXPECT_EQ(file.substeps, code.substeps);
  EXPECT_EQ(file.aerodynamics.body_drag, code.aerodynamics.body_drag);
  EXPECT_EQ(file.aerodynamics.rotor_drag, code.aerodynamics.rotor_drag);
  EXPECT_EQ(file.wind.gusts.sigma_m_s, code.wind.gusts.sigma_m_s);
  EXPECT_EQ(file.wind.gusts.length_scale_m, code.wind.gusts.length_scale_m);
  EXPECT_EQ(file.imu.gyro_noise_density, code.imu.gyro_noise_density);
  EXPECT_EQ(file.imu.gyro_random_walk, code.imu.gyro_random_walk);
  EXPECT_EQ(file.imu.accel_noise_density, code.imu.accel_noise_density);
  EXPECT_EQ(file.imu.accel_random_walk, code.imu.accel_random_walk);
  EXPECT_EQ(file.pose.rate_hz, 20.0);
  EXPECT_EQ(file.pose.position_sigma_m, 0.01);
  EXPECT_EQ(file.pose.attitude_sigma_deg, code.pose.attitude_sigma_deg);
  EXPECT_EQ(file.imu.rate_hz, 1000.0);
  EXPECT_EQ(substep_ns(file), 250000u);
  // ADIS16448 datasheet: 0.0066 deg/s/sqrt(Hz), 0.23 mg/sqrt(Hz).
  EXPECT_NEAR(code.imu.gyro_noise_density, 0.0066 * test::kPi / 180.0, 1e-8);
  EXPECT_NEAR(code.imu.accel_noise_density, 0.23e-3 * 9.80665, 1e-7);
}

// Every shipped sim config loads and builds a plant (so deploy/sim never rots).
TEST(SimConfig, EveryShippedFileLoads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::deploy_path("sim"))) {
    if (entry.path().extension() != ".yaml") {
      continue;
    }
    SCOPED_TRACE(entry.path().string());
    const SimConfig c = load_sim_file(entry.path().string());
    EXPECT_NO_THROW(Plant(test::firefly_model(), c));
    ++files;
  }
  EXPECT_GE(files, 2);
}

TEST(SimConfig, ReadsNestedValuesAndFaults) {
  const SimConfig c = load(R"(seed: 99
integration: {step: 0.002, substeps: 8}
wind: {mean: [1, 2, 0], gusts: {enabled: true, airspeed: 3.0}}
sensors: {pose: {latency: 0.03, rate_hz: 50}}
faults:
  rotor_loss: [{time: 2.5, rotor_index: 1, thrust_fraction: 0.25}]
  pose_dropout: [{start: 1.0, duration: 0.2}]
  imu_spike: [{time: 3.0, gyro: [1, 0, 0]}]
)");
  EXPECT_EQ(c.seed, 99u);
  EXPECT_EQ(substep_ns(c), 250000u);
  EXPECT_EQ(c.wind.mean_W, Eigen::Vector3d(1, 2, 0));
  EXPECT_TRUE(c.wind.gusts.enabled);
  EXPECT_EQ(c.wind.gusts.airspeed_m_s, 3.0);
  EXPECT_EQ(c.pose.latency_s, 0.03);
  ASSERT_EQ(c.faults.rotor_losses.size(), 1u);
  EXPECT_EQ(c.faults.rotor_losses[0].rotor_index, 1);
  EXPECT_EQ(c.faults.rotor_losses[0].thrust_fraction, 0.25);
  ASSERT_EQ(c.faults.pose_dropouts.size(), 1u);
  EXPECT_EQ(c.faults.pose_dropouts[0].duration_s, 0.2);
  ASSERT_EQ(c.faults.imu_spikes.size(), 1u);
  EXPECT_EQ(c.faults.imu_spikes[0].accel_B, Eigen::Vector3d::Zero());
}

// Each rejection names the key path and says why (an unknown key: its map's path, and the key).
TEST(SimConfig, UnknownKeysNameTheirPath) {
  expect_error("sensors: {imu: {gyro_noise_densty: 1.0}}\n", "sensors.imu",
               "unknown key 'gyro_noise_densty'");
  expect_error("wind: {gust: {}}\n", "wind", "unknown key 'gust'");
  expect_error("faults: {rotor_loss: [{time: 1, rotor_index: 0, fraction: 0}]}\n",
               "faults.rotor_loss[0]", "unknown key 'fraction'");
  expect_error("sead: 1\n", "", "unknown key 'sead'");
}

TEST(SimConfig, BadValuesNameTheirPathAndReason) {
  expect_error("integration: {substeps: 0}\n", "integration.substeps", "1..");
  expect_error("integration: {step: 0.01, substeps: 2}\n", "integration.substeps", "1 ms");
  expect_error("integration: {step: 0.001, substeps: 3}\n", "integration.step", "divisible");
  expect_error("sensors: {pose: {rate_hz: 30}}\n", "sensors.pose.rate_hz", "multiple");
  expect_error("sensors: {imu: {rate_hz: -1}}\n", "sensors.imu.rate_hz", "> 0");
  expect_error("sensors: {imu: {accel_noise_density: -0.1}}\n", "sensors.imu.accel_noise_density",
               ">= 0");
  expect_error("sensors: {pose: {latency: 2}}\n", "sensors.pose.latency", "[0, 1]");
  expect_error("wind: {gusts: {length_scale: [1, 0, 1]}}\n", "wind.gusts.length_scale", "> 0");
  expect_error("initial: {position: [0, 0, -1]}\n", "initial.position", "z must be >= 0");
  expect_error("aerodynamics: {body_drag: [0.1, 0.1]}\n", "aerodynamics.body_drag", "3");
  expect_error("faults: {rotor_loss: [{time: 1, rotor_index: 0, thrust_fraction: 1.5}]}\n",
               "faults.rotor_loss[0].thrust_fraction", "[0, 1]");
  expect_error("faults: {rotor_loss: [{time: 1}]}\n", "faults.rotor_loss[0]", "rotor_index");
  expect_error("faults: {pose_dropout: [{start: 1, duration: 0}]}\n",
               "faults.pose_dropout[0].duration", "> 0");
  expect_error("faults: {imu_spike: {time: 1}}\n", "faults.imu_spike", "sequence");
  expect_error("faults: {imu_spike: [{time: 1}]}\n", "faults.imu_spike[0].gyro", "gyro or accel");
}

// A changed grid must still fit the rates left at their defaults (20 Hz pose on a 300 us grid?).
TEST(SimConfig, DefaultRatesMustFitAChangedGrid) {
  expect_error("integration: {step: 0.0009, substeps: 3}\n", "integration", "sensors.imu.rate_hz");
}

}  // namespace
}  // namespace mavstack::sim
