#include "mavstack/trajectory/trajectory_request_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"

namespace mavstack::trajectory {
namespace {
using config::ConfigError;
using config::ConfigNode;

void expect_error(const std::string& yaml, const std::string& what) {
  try {
    load_trajectory_request(ConfigNode::load_string(yaml, "req.yaml"));
    FAIL() << "no error for " << yaml;
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), what);
  }
}

// All keys read with their units; absent keys keep the defaults.
TEST(LoadTrajectoryRequest, ReadsEveryKey) {
  const TrajectoryRequest r = load_trajectory_request(ConfigNode::load_string(
      "waypoints:\n"
      "  - {position: [0, 0, 1], yaw: 0.5}\n"
      "  - {position: [1, 0, 1], velocity: [0.5, 0, 0]}\n"
      "  - {position: [2, 0, 1]}\n"
      "optimize: snap\n"
      "degree: 8\n"
      "limits: {velocity: 2, jerk: 10}\n"
      "segment_times: [1, 2]\n",
      "req.yaml"));
  ASSERT_EQ(r.waypoints.size(), 3u);
  EXPECT_EQ(r.waypoints[0].yaw, 0.5);
  EXPECT_FALSE(r.waypoints[1].yaw.has_value());
  EXPECT_EQ(*r.waypoints[1].derivatives_W[0], Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(r.optimize, Objective::kSnap);
  EXPECT_EQ(r.degree, 8);
  EXPECT_EQ(r.limits.max[0], 2.0);
  EXPECT_TRUE(std::isinf(r.limits.max[1]));
  EXPECT_EQ(r.limits.max[2], 10.0);
  EXPECT_EQ(r.segment_times_s, std::vector<double>({1.0, 2.0}));
}

// Each bad key is reported at its line and column with its key path and reason.
TEST(LoadTrajectoryRequest, RejectsBadKeysAtTheirLocation) {
  expect_error("waypoints: []\noptimise: jerk\n",
               "req.yaml:2:1: unknown key 'optimise' (known: waypoints, optimize, degree, limits, segment_times)");
  expect_error("waypoints:\n  - {position: [0, 0]}\n", "req.yaml:2:16: waypoints[0].position: expected 3 numbers, got 2");
  expect_error("waypoints: []\noptimize: crackle\n",
               "req.yaml:2:11: optimize: unknown objective 'crackle' (known: velocity, acceleration, jerk, snap)");
  expect_error("waypoints: []\nlimits: {velocity: -1}\n", "req.yaml:2:20: limits.velocity: must be > 0");
  expect_error("waypoints: []\nlimits: {velocity: .nan}\n",
               "req.yaml:2:20: limits.velocity: expected a finite number, got .nan");
  expect_error("degree: 10\n", "req.yaml:1:1: missing required key 'waypoints'");
}

// A rejection of the validator is located at the key it names, or the nearest parent in the file.
TEST(LoadTrajectoryRequest, RejectionsPointIntoTheFile) {
  const ConfigNode root = ConfigNode::load_string(
      "waypoints:\n  - {position: [0, 0, 1]}\n  - {position: [0, 0, 1]}\ndegree: 8\n", "req.yaml");
  const TrajectoryRequest r = load_trajectory_request(root);
  const PlanOutcome out = plan_trajectory(r, TrajectoryServiceConfig{});
  ASSERT_TRUE(out.rejection.has_value());
  EXPECT_EQ(std::string(to_config_error(root, *out.rejection).what()),
            "req.yaml:3:16: waypoints[1].position: repeats the previous waypoint [0, 0, 1]");
  EXPECT_EQ(std::string(to_config_error(root, Rejection{"degree", "too low"}).what()), "req.yaml:4:9: degree: too low");
  EXPECT_EQ(std::string(to_config_error(root, Rejection{"segment_times[1]", "x"}).what()), "req.yaml:1:1: segment_times[1]: x");
}

// Service options: geofence required, max_segments and max_allocation_iterations positive.
TEST(LoadTrajectoryServiceConfig, ReadsAndValidates) {
  const TrajectoryServiceConfig c = load_trajectory_service_config(
      ConfigNode::load_string("max_segments: 50\ngeofence: {min: [-10, -10, 0], max: [10, 10, 5]}\n", "svc.yaml"));
  EXPECT_EQ(c.max_segments, 50u);
  EXPECT_EQ(c.geofence_max_W, Eigen::Vector3d(10, 10, 5));
  const auto error = [](const std::string& yaml) {
    try {
      load_trajectory_service_config(ConfigNode::load_string(yaml, "svc.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("max_segments: 10\n"), "svc.yaml:1:1: missing required key 'geofence'");
  EXPECT_EQ(error("max_segments: 0\ngeofence: {min: [0, 0, 0], max: [1, 1, 1]}\n"), "svc.yaml:1:15: max_segments: must be > 0");
  EXPECT_EQ(error("geofence: {min: [0, 0, 0], max: [1, 0, 1]}\n"), "svc.yaml:1:33: geofence.max: must exceed min on every axis");
  EXPECT_EQ(error("geofence: {min: [0, 0, 0], max: [1, 1, 1]}\nmax_segs: 3\n"),
            "svc.yaml:2:1: unknown key 'max_segs' (known: max_segments, geofence, max_allocation_iterations)");
}

// Every shipped request under deploy/trajectories/ loads and plans.
TEST(DeployTrajectories, EveryFileLoadsAndPlans) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(paths::data_file("trajectories"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const TrajectoryRequest r = load_trajectory_request(ConfigNode::load_file(entry.path().string()));
    const PlanOutcome out = plan_trajectory(r, TrajectoryServiceConfig{});
    EXPECT_TRUE(out.plan.has_value()) << entry.path() << ": " << (out.rejection ? out.rejection->message() : "");
  }
  EXPECT_GE(files, 6);
}
}  // namespace
}  // namespace mavstack::trajectory
