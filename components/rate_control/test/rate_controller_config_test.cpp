#include <gtest/gtest.h>

#include <string>

#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/config/config_test_support.hpp"
#include "mavstack/rate_control/rate_controller.hpp"
#include "mavstack/rate_control/rate_controller_config.hpp"

namespace mavstack::rate_control {
namespace {
using config::ConfigError;
using config::ConfigNode;

constexpr const char* kName = "test/rate_control.yaml";

RateControllerConfig load(const std::string& doc) {
  return load_rate_controller_config(ConfigNode::load_string(doc, kName));
}

ConfigError error_of(const std::string& doc) { return config::config_error_of(&load_rate_controller_config, doc, kName); }

// The shipped file loads and equals the documented defaults.
TEST(RateControllerConfig, ShippedFileMatchesDefaults) {
  const RateControllerConfig c = load_rate_controller_config(
      ConfigNode::load_file(paths::data_file("control/rate_control.yaml")));
  const RateControllerConfig d;
  EXPECT_EQ(c.k_w, d.k_w);
  EXPECT_EQ(c.command_timeout_s, d.command_timeout_s);
  EXPECT_EQ(c.fallback_thrust, d.fallback_thrust);
  EXPECT_EQ(c.fallback_level_gain, d.fallback_level_gain);
  EXPECT_EQ(c.fallback_max_rate, d.fallback_max_rate);
  EXPECT_NO_THROW(RateController{c});
}

// Every key is read.
TEST(RateControllerConfig, ReadsEveryKey) {
  const RateControllerConfig c = load(
      "k_w: [18, 17, 6]\ncommand_timeout_s: 0.02\nfallback_thrust: 9.7\nfallback_level_gain: 1.5\n"
      "fallback_max_rate: 0.5\n");
  EXPECT_EQ(c.k_w, Eigen::Vector3d(18, 17, 6));
  EXPECT_EQ(c.command_timeout_s, 0.02);
  EXPECT_EQ(c.fallback_thrust, 9.7);
  EXPECT_EQ(c.fallback_level_gain, 1.5);
  EXPECT_EQ(c.fallback_max_rate, 0.5);
}

// A negative gain is named by key path and line.
TEST(RateControllerConfig, RejectsNegativeGain) {
  const ConfigError e = error_of("command_timeout_s: 0.05\nk_w: [20, -20, 8]\n");
  EXPECT_EQ(e.key_path(), "k_w");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.reason().find("> 0"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("test/rate_control.yaml:2:"), std::string::npos) << e.what();
}

// NaN is rejected at its element.
TEST(RateControllerConfig, RejectsNan) {
  const ConfigError e = error_of("k_w: [20, .nan, 8]\n");
  EXPECT_NE(e.key_path().find("k_w"), std::string::npos) << e.what();
  const ConfigError t = error_of("command_timeout_s: .nan\n");
  EXPECT_EQ(t.key_path(), "command_timeout_s");
}

// A zero timeout would make every command stale.
TEST(RateControllerConfig, RejectsZeroTimeout) {
  const ConfigError e = error_of("command_timeout_s: 0\n");
  EXPECT_EQ(e.key_path(), "command_timeout_s");
}

// A typo is an unknown key at its own line.
TEST(RateControllerConfig, RejectsUnknownKey) {
  const ConfigError e = error_of("k_w: [20, 20, 8]\ncommand_timout_s: 0.05\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.reason().find("unknown key 'command_timout_s'"), std::string::npos) << e.what();
}
}  // namespace
}  // namespace mavstack::rate_control
