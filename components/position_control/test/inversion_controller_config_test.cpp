#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/config/config_test_support.hpp"
#include "mavstack/position_control/inversion_controller.hpp"
#include "mavstack/position_control/inversion_controller_config.hpp"

namespace mavstack::position_control {
namespace {
using config::ConfigError;
using config::ConfigNode;

constexpr const char* kName = "test/position_control.yaml";

InversionControllerConfig load(const std::string& doc) {
  return load_inversion_controller_config(ConfigNode::load_string(doc, kName));
}

ConfigError error_of(const std::string& doc) { return config::config_error_of(&load_inversion_controller_config, doc, kName); }

// An empty map keeps every documented default.
TEST(InversionControllerConfig, EmptyMapKeepsDefaults) {
  const InversionControllerConfig c = load("{}");
  const InversionControllerConfig d;
  EXPECT_EQ(c.poles_xy, d.poles_xy);
  EXPECT_EQ(c.poles_z, d.poles_z);
  EXPECT_EQ(c.thrust_min, d.thrust_min);
  EXPECT_EQ(c.accel_filter_cutoff_hz, d.accel_filter_cutoff_hz);
  EXPECT_EQ(c.yaw_feedforward, YawFeedforward::kExact);
}

// The shipped file loads, builds a controller, and says what the struct says ("shown with its default").
TEST(InversionControllerConfig, ShippedFileMatchesDefaults) {
  const InversionControllerConfig c = load_inversion_controller_config(
      ConfigNode::load_file(paths::data_file("control/position_control.yaml")));
  const InversionControllerConfig d;
  EXPECT_EQ(c.poles_xy, d.poles_xy);
  EXPECT_EQ(c.poles_z, d.poles_z);
  EXPECT_EQ(c.yaw_kp, d.yaw_kp);
  EXPECT_EQ(c.yaw_ki, d.yaw_ki);
  EXPECT_EQ(c.yaw_integral_max, d.yaw_integral_max);
  EXPECT_EQ(c.yaw_feedforward, d.yaw_feedforward);
  EXPECT_EQ(c.gravity, d.gravity);
  EXPECT_EQ(c.thrust_min, d.thrust_min);
  EXPECT_EQ(c.thrust_max, d.thrust_max);
  EXPECT_EQ(c.max_rate_xy, d.max_rate_xy);
  EXPECT_EQ(c.max_rate_z, d.max_rate_z);
  EXPECT_EQ(c.accel_filter_cutoff_hz, d.accel_filter_cutoff_hz);
  EXPECT_EQ(c.max_state_gap_s, d.max_state_gap_s);
  EXPECT_EQ(c.fallback_level_gain, d.fallback_level_gain);
  EXPECT_NO_THROW(InversionController{c});
}

// Every key is read (a value different from the default arrives in the struct).
TEST(InversionControllerConfig, ReadsEveryKey) {
  const InversionControllerConfig c = load(
      "poles_xy: [-1, -2, -9]\npoles_z: [-1.5, -2.5, -7]\nyaw_kp: 1.5\nyaw_ki: 0.2\nyaw_integral_max: 0.1\n"
      "yaw_feedforward: eq8\ngravity: 9.8\nthrust_min: 1\nthrust_max: 15\nmax_rate_xy: 3\nmax_rate_z: 1\n"
      "accel_filter_cutoff_hz: 0\nmax_state_gap_s: 0.1\nfallback_level_gain: 1\n");
  EXPECT_EQ(c.poles_xy, Eigen::Vector3d(-1, -2, -9));
  EXPECT_EQ(c.poles_z, Eigen::Vector3d(-1.5, -2.5, -7));
  EXPECT_EQ(c.yaw_kp, 1.5);
  EXPECT_EQ(c.yaw_ki, 0.2);
  EXPECT_EQ(c.yaw_integral_max, 0.1);
  EXPECT_EQ(c.yaw_feedforward, YawFeedforward::kEq8);
  EXPECT_EQ(c.gravity, 9.8);
  EXPECT_EQ(c.thrust_min, 1.0);
  EXPECT_EQ(c.thrust_max, 15.0);
  EXPECT_EQ(c.max_rate_xy, 3.0);
  EXPECT_EQ(c.max_rate_z, 1.0);
  EXPECT_EQ(c.accel_filter_cutoff_hz, 0.0);
  EXPECT_EQ(c.max_state_gap_s, 0.1);
  EXPECT_EQ(c.fallback_level_gain, 1.0);
}

// A positive (unstable) pole is rejected at its key and line.
TEST(InversionControllerConfig, RejectsPositivePoleAtKey) {
  const ConfigError e = error_of("yaw_kp: 2\npoles_xy: [-2, 3, -8]\n");
  EXPECT_EQ(e.key_path(), "poles_xy");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.reason().find("< 0"), std::string::npos) << e.what();
}

// The jerk-loop pole must be the fastest: otherwise the cascade reading of K is meaningless.
TEST(InversionControllerConfig, RejectsSlowJerkPole) {
  const ConfigError e = error_of("poles_z: [-2, -9, -8]\n");
  EXPECT_EQ(e.key_path(), "poles_z");
  EXPECT_NE(e.reason().find("fastest"), std::string::npos) << e.what();
}

// NaN is not a gain: ConfigNode names the key.
TEST(InversionControllerConfig, RejectsNanAtKey) {
  const ConfigError e = error_of("yaw_kp: .nan\n");
  EXPECT_EQ(e.key_path(), "yaw_kp");
  EXPECT_EQ(e.line(), 1);
}

// Negative gains are rejected with the key path.
TEST(InversionControllerConfig, RejectsNegativeGainAtKey) {
  const ConfigError e = error_of("yaw_ki: -0.1\n");
  EXPECT_EQ(e.key_path(), "yaw_ki");
  EXPECT_NE(e.reason().find(">= 0"), std::string::npos) << e.what();
}

// A typo is an unknown key, reported at its own line.
TEST(InversionControllerConfig, RejectsUnknownKey) {
  const ConfigError e = error_of("yaw_kp: 2\npoles_yx: [-2, -3, -8]\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.reason().find("unknown key 'poles_yx'"), std::string::npos) << e.what();
}

// Thrust limits must form a non-empty range.
TEST(InversionControllerConfig, RejectsInvertedThrustRange) {
  const ConfigError e = error_of("thrust_min: 5\nthrust_max: 4\n");
  EXPECT_EQ(e.key_path(), "thrust_max");
}

// The feed-forward choice is one of two names.
TEST(InversionControllerConfig, RejectsUnknownYawFeedforward) {
  const ConfigError e = error_of("yaw_feedforward: exakt\n");
  EXPECT_EQ(e.key_path(), "yaw_feedforward");
  EXPECT_NE(e.reason().find("exakt"), std::string::npos) << e.what();
}

// A struct filled in code is validated by the constructor too.
TEST(InversionControllerConfig, ConstructorRejectsInvalidStruct) {
  InversionControllerConfig c;
  c.max_state_gap_s = 0.0;
  EXPECT_THROW(InversionController{c}, std::invalid_argument);
  c = InversionControllerConfig{};
  c.poles_xy.x() = std::nan("");
  EXPECT_THROW(InversionController{c}, std::invalid_argument);
}
}  // namespace
}  // namespace mavstack::position_control
