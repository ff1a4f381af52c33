// The scenario loader: shipped-style files load; every rejection names the key path and the reason.
#include <gtest/gtest.h>

#include <string>

#include "mavstack/config/config_node.hpp"
#include "mavstack/config/config_test_support.hpp"
#include "mavstack/scenario/scenario.hpp"

namespace mavstack::scenario {
namespace {
// Stands in for a file in deploy/scenarios/: relative paths resolve to the shipped deployments and
// trajectories.
const std::string kName = std::string(MAVSTACK_SOURCE_DIR) + "/deploy/scenarios/test.yaml";

const char* const kHead =
    "scenario:\n"
    "  name: test\n"
    "  deployment: ../deployments/sim_composed.yaml\n";

config::ConfigError error_of(const std::string& doc) { return config::config_error_of(&load_scenario, doc, kName); }

void expect_error(const std::string& doc, const std::string& key_path, const std::string& reason) {
  const config::ConfigError e = error_of(doc);
  EXPECT_EQ(e.key_path(), key_path) << e.what();
  EXPECT_EQ(e.reason(), reason) << e.what();
}

// A hover and a trajectory phase with every override: all read, paths resolved, defaults kept.
TEST(LoadScenario, ReadsPhasesAndOverrides) {
  const Scenario s = load_scenario(config::ConfigNode::load_string(
      std::string(kHead) +
          "  seed: 7\n  clock: realtime\n  lockstep: {retries: 2}\n  vehicle: ../vehicles/firefly.yaml\n  sim: {wind: {mean: [1.0, 0.0, 0.0]}}\n"
          "  set: [controller.k_p=1]\n"
          "phases:\n"
          "  - {name: takeoff, trajectory: ../trajectories/takeoff.yaml, settle_s: 1.5}\n"
          "  - {name: hover, hover_s: 3.0}\n",
      kName));
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.deployment, std::string(MAVSTACK_SOURCE_DIR) + "/deploy/deployments/sim_composed.yaml");
  EXPECT_EQ(s.timeout_s, 900.0);
  ASSERT_TRUE(s.seed.has_value());
  EXPECT_EQ(*s.seed, 7u);
  EXPECT_EQ(s.clock, "realtime");
  EXPECT_EQ(s.lockstep, "{retries: 2}");
  EXPECT_NE(s.vehicle.find("vehicles/firefly.yaml"), std::string::npos);
  ASSERT_TRUE(s.sim_yaml.has_value());
  EXPECT_NE(s.sim_yaml->find("wind"), std::string::npos);
  EXPECT_EQ(s.sets, std::vector<std::string>{"controller.k_p=1"});
  ASSERT_EQ(s.phases.size(), 2u);
  EXPECT_EQ(s.phases[0].name, "takeoff");
  EXPECT_TRUE(s.phases[0].request.has_value());
  EXPECT_EQ(s.phases[0].duration_s, 1.5);
  EXPECT_EQ(s.phases[1].name, "hover");
  EXPECT_FALSE(s.phases[1].request.has_value());
  EXPECT_EQ(s.phases[1].duration_s, 3.0);
}

// Each bad value is rejected with its key path and the reason `mav fly` prints.
TEST(LoadScenario, RejectsBadHeadNamingTheKey) {
  const std::string phases = "phases:\n  - {name: hover, hover_s: 1.0}\n";
  expect_error("scenario:\n  name: \"\"\n  deployment: x.yaml\n" + phases, "scenario.name",
               "must be 1 to 64 characters (FlightPhase.scenario)");
  expect_error(std::string(kHead) + "  timeout_s: 0\n" + phases, "scenario.timeout_s", "must be > 0");
  expect_error(std::string(kHead) + "  clock: fast\n" + phases, "scenario.clock",
               "expected lockstep or realtime, got 'fast'");
  expect_error(std::string(kHead) + "  lockstep: {retries: -1}\n" + phases, "scenario.lockstep.retries",
               "must be in 0..100");
  expect_error(std::string(kHead) + "  seeds: 1\n" + phases, "scenario",
               "unknown key 'seeds' (known: name, deployment, timeout_s, vehicle, seed, clock, lockstep, sim, set)");
  expect_error("scenario:\n  name: test\n" + phases, "scenario", "missing required key 'deployment'");
  expect_error(std::string(kHead) + "phase: []\n", "", "unknown key 'phase' (known: scenario, phases)");
}

// Phases: a non-empty list, each either a trajectory or a hover, with valid times and names.
TEST(LoadScenario, RejectsBadPhasesNamingTheKey) {
  expect_error(std::string(kHead) + "phases: []\n", "phases", "expected a non-empty list of phases");
  expect_error(std::string(kHead) + "phases:\n  - {name: a, hover_s: 0}\n", "phases[0].hover_s", "must be > 0");
  expect_error(std::string(kHead) + "phases:\n  - {name: a, hover_s: 1, trajectory: ../trajectories/land.yaml}\n",
               "phases[0].trajectory", "a phase has either trajectory or hover_s");
  expect_error(std::string(kHead) + "phases:\n  - {name: a}\n", "phases[0].trajectory",
               "a phase has either trajectory or hover_s");
  expect_error(std::string(kHead) + "phases:\n  - {name: a, trajectory: ../trajectories/land.yaml, settle_s: -1}\n",
               "phases[0].settle_s", "must be >= 0");
  expect_error(std::string(kHead) + "phases:\n  - {name: a, hover_s: 1}\n  - {name: " + std::string(65, 'x') +
                   ", hover_s: 1}\n",
               "phases[1].name", "must be 1 to 64 characters (FlightPhase.name)");
  expect_error(std::string(kHead) + "phases:\n  - {name: a, hover_s: 1, settle: 2}\n", "phases[0]",
               "unknown key 'settle' (known: name, trajectory, hover_s, settle_s)");
}

// An error inside a file the scenario names is that file's error, with its own line.
TEST(LoadScenario, ErrorsInNamedFilesNameThatFile) {
  const config::ConfigError e = error_of(std::string(kHead) + "phases:\n  - {name: a, trajectory: no_such.yaml}\n");
  EXPECT_NE(e.file().find("no_such.yaml"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("cannot open file"), std::string::npos) << e.what();
  const config::ConfigError v = error_of(std::string(kHead) + "  sim: {wind: {meen: 1}}\nphases:\n  - {name: a, hover_s: 1}\n");
  EXPECT_EQ(v.file(), kName);
  EXPECT_NE(v.reason().find("unknown key 'meen'"), std::string::npos) << v.what();
}
}  // namespace
}  // namespace mavstack::scenario
