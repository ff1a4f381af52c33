// Strict loading of the estimator options and the shipped deploy files.
#include <gtest/gtest.h>

#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/sysid/sysid_config.hpp"

namespace mavstack::sysid {
namespace {

std::string deploy_path(const std::string& relative) { return paths::data_file(relative); }

// The shipped file's options are the documented defaults.
TEST(SysidConfig, ShippedOptionsAreTheDefaults) {
  const auto root = config::ConfigNode::load_file(deploy_path("sysid/sysid.yaml"));
  const SysidOptions o = load_sysid_options(root.child("options"));
  const SysidOptions d;
  EXPECT_EQ(o.rest_duration_s, d.rest_duration_s);
  EXPECT_EQ(o.gyro_noise_sigma, d.gyro_noise_sigma);
  EXPECT_EQ(o.accel_noise_sigma, d.accel_noise_sigma);
  EXPECT_EQ(o.unmodeled_accel_density, d.unmodeled_accel_density);
  EXPECT_EQ(o.initial_k_w_sigma, d.initial_k_w_sigma);
  EXPECT_EQ(o.convergence_tolerance, d.convergence_tolerance);
}

void expect_error(const std::string& text, const std::string& key, const std::string& reason) {
  try {
    load_sysid_options(config::ConfigNode::load_string(text, "options.yaml"));
    FAIL() << "accepted: " << text;
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

// Every rejection names the key and the reason.
TEST(SysidConfig, RejectsBadOptionsNamingTheKey) {
  expect_error("rest_duration: 1.0\n", "rest_duration", "unknown");
  expect_error("gyro_noise_sigma: 0\n", "gyro_noise_sigma", "must be > 0");
  expect_error("initial_k_w_sigma: [1e-3, 0, 1e-3]\n", "initial_k_w_sigma", "must be > 0");
  expect_error("convergence_tolerance: 1.5\n", "convergence_tolerance", "(0, 1)");
  expect_error("trace_period_s: -1\n", "trace_period_s", "must be > 0");
}

}  // namespace
}  // namespace mavstack::sysid
