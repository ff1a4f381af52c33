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

/// The overrides that put `component` into the scenario's clock mode ("lockstep" or "realtime"; none
/// for ""): the plant's `mode`; the rate loop's `trigger` (lockstep: it answers each command with its IMU
/// sample; real time: it runs on every sample); the estimator's `ordered_inputs` (lockstep: inputs in
/// write order, the same flight in every deployment; real time: each on its own delivery thread, lower
/// latency, there is no one flight to reproduce).
/// Kept on its own: how the clock mode reaches the deployment is being reworked (lockstep/clock mode), and
/// this function, matching component types by name, is what that rework replaces.
std::vector<std::string> clock_mode_overrides(const std::string& mode, const DeployedComponent& component);

/// The scenario's overrides, found by component type in `components` (in deployment order): for each
/// plant `wait_for_truth_readers=1` (its clock starts once the ground station reads ground truth),
/// `extra_readers=1` if `recording` (the recorder reads every topic the plant waits for and is not a
/// stack reader), the seed and the sim overlay; the clock mode (clock_mode_overrides); then every
/// component's `vehicle`, then the scenario's raw `set` texts.
/// @throws std::invalid_argument if the scenario sets seed, mode or sim and there is no plant.
std::vector<std::string> deployment_overrides(const Scenario& scenario, const std::vector<DeployedComponent>& components,
                                              bool recording);
}  // namespace mavstack::scenario
