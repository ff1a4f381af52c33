// The overrides a scenario lays over its deployment, as the texts `mav launch --set` gets.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mavstack/scenario/scenario_overrides.hpp"

namespace mavstack::scenario {
namespace {
const std::vector<DeployedComponent> kStack = {
    {"plant", "plant"}, {"estimator", "estimator"}, {"rate", "rate_controller"}, {"controller", "position_controller"}};

// A scenario without overrides still has the plant wait for the ground station's truth reader.
TEST(DeploymentOverrides, PlainScenarioOnlyWaitsForTruthReaders) {
  Scenario s;
  EXPECT_EQ(deployment_overrides(s, kStack, false), std::vector<std::string>{"plant.wait_for_truth_readers=1"});
  EXPECT_EQ(deployment_overrides(s, kStack, true),
            (std::vector<std::string>{"plant.wait_for_truth_readers=1", "plant.extra_readers=1"}));
}

// Seed and sim overlay: the plant's keys, then the vehicle for every component, then the raw texts. The
// clock is no component's key: it goes to mav launch as --clock and --lockstep.
TEST(DeploymentOverrides, EveryOverrideInOrder) {
  Scenario s;
  s.seed = 5;
  s.sim_yaml = "{wind: {mean: [2, 0, 0]}}";
  s.clock = "lockstep";
  s.vehicle = "/abs/quad_x.yaml";
  s.sets = {"controller.k_p=2"};
  EXPECT_EQ(deployment_overrides(s, kStack, false),
            (std::vector<std::string>{"plant.wait_for_truth_readers=1", "plant.sim.seed=5",
                                      "plant.sim={wind: {mean: [2, 0, 0]}}", "*.vehicle=/abs/quad_x.yaml",
                                      "controller.k_p=2"}));
}

// The scenario's clock and lockstep settings as mav launch's options; nothing where it gives none.
TEST(ClockArguments, AsLaunchOptions) {
  Scenario s;
  EXPECT_TRUE(clock_arguments(s).empty());
  s.clock = "realtime";
  EXPECT_EQ(clock_arguments(s), (std::vector<std::string>{"--clock", "realtime"}));
  s.lockstep = "{retries: 0}";
  EXPECT_EQ(clock_arguments(s), (std::vector<std::string>{"--clock", "realtime", "--lockstep", "{retries: 0}"}));
}

// Plant overrides without a plant are an error naming the deployment; a vehicle alone is fine.
TEST(DeploymentOverrides, PlantOverridesNeedAPlant) {
  Scenario s;
  s.deployment = "demo.yaml";
  s.seed = 3;
  const std::vector<DeployedComponent> demo = {{"source", "demo_source"}};
  try {
    deployment_overrides(s, demo, false);
    FAIL() << "accepted a seed without a plant";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "scenario sets seed or sim, but demo.yaml has no plant");
  }
  s.seed.reset();
  s.clock = "realtime";  // a clock needs no plant (a demo deployment runs on either)
  s.vehicle = "/abs/v.yaml";
  EXPECT_EQ(deployment_overrides(s, demo, false), std::vector<std::string>{"*.vehicle=/abs/v.yaml"});
}
}  // namespace
}  // namespace mavstack::scenario
