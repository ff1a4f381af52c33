#pragma once
// What a scenario changes in its deployment, as `--set COMPONENT.KEY=VALUE` texts for `mav launch`.
// Pure: the caller lists the deployment's components (name and type) and checks that the texts load.
#include <string>
#include <vector>

#include "mavstack/scenario/scenario.hpp"

namespace mavstack::scenario {
/// A component of the deployment: instance name and component type ("plant", "estimator", ...).
struct DeployedComponent {
  std::string name;
  std::string type;
};

/// The scenario's clock for `mav launch`: `--clock MODE` and `--lockstep MAP` where the scenario gives them.
/// Every component reads the clock from its process; no component key depends on it.
std::vector<std::string> clock_arguments(const Scenario& scenario);

/// The scenario's overrides, found by component type in `components` (in deployment order): for each
/// plant `wait_for_truth_readers=1` (its clock starts once the ground station reads ground truth),
/// `extra_readers=1` if `recording` (the recorder reads every topic the plant waits for and is not a
/// stack reader), the seed and the sim overlay; then every component's `vehicle`, then the scenario's raw
/// `set` texts. @throws std::invalid_argument if the scenario sets seed or sim and there is no plant.
std::vector<std::string> deployment_overrides(const Scenario& scenario, const std::vector<DeployedComponent>& components,
                                              bool recording);
}  // namespace mavstack::scenario
