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

// Seed, sim overlay and lockstep mode: the plant's keys, then the rate loop's and estimator's mode keys in
// deployment order, then the vehicle for every component, then the raw texts.
TEST(DeploymentOverrides, EveryOverrideInOrder) {
  Scenario s;
  s.seed = 5;
  s.sim_yaml = "{wind: {mean: [2, 0, 0]}}";
  s.mode = "lockstep";
  s.vehicle = "/abs/quad_x.yaml";
  s.sets = {"controller.k_p=2"};
  EXPECT_EQ(deployment_overrides(s, kStack, false),
            (std::vector<std::string>{"plant.wait_for_truth_readers=1", "plant.sim.seed=5",
                                      "plant.sim={wind: {mean: [2, 0, 0]}}", "plant.mode=lockstep",
                                      "estimator.ordered_inputs=true", "rate.trigger=command",
                                      "*.vehicle=/abs/quad_x.yaml", "controller.k_p=2"}));
}

// The clock mode per component type: lockstep and real time, nothing for other types or no mode.
TEST(ClockModeOverrides, PerComponentType) {
  EXPECT_EQ(clock_mode_overrides("realtime", {"p", "plant"}), std::vector<std::string>{"p.mode=realtime"});
  EXPECT_EQ(clock_mode_overrides("realtime", {"r", "rate_controller"}), std::vector<std::string>{"r.trigger=imu"});
  EXPECT_EQ(clock_mode_overrides("lockstep", {"r", "rate_controller"}), std::vector<std::string>{"r.trigger=command"});
  EXPECT_EQ(clock_mode_overrides("realtime", {"e", "estimator"}), std::vector<std::string>{"e.ordered_inputs=false"});
  EXPECT_TRUE(clock_mode_overrides("lockstep", {"c", "position_controller"}).empty());
  EXPECT_TRUE(clock_mode_overrides("", {"p", "plant"}).empty());
}

// Plant overrides without a plant are an error naming the deployment; a vehicle alone is fine.
TEST(DeploymentOverrides, PlantOverridesNeedAPlant) {
  Scenario s;
  s.deployment = "demo.yaml";
  s.mode = "realtime";
  const std::vector<DeployedComponent> demo = {{"source", "demo_source"}};
  try {
    deployment_overrides(s, demo, false);
    FAIL() << "accepted a mode without a plant";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "scenario sets seed, mode or sim, but demo.yaml has no plant");
  }
  s.mode.clear();
  s.vehicle = "/abs/v.yaml";
  EXPECT_EQ(deployment_overrides(s, demo, false), std::vector<std::string>{"*.vehicle=/abs/v.yaml"});
}
}  // namespace
}  // namespace mavstack::scenario
