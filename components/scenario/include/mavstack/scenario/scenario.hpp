#pragma once
// A scenario file (`mav fly`): the deployment to fly, overrides of its configs, and the phases, each a
// trajectory request or a hover. Pure C++: the loader validates everything a flight needs before any
// process starts.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mavstack/trajectory/trajectory_request.hpp"

namespace mavstack::config {
class ConfigNode;
}  // namespace mavstack::config

namespace mavstack::scenario {
/// One phase: a trajectory flown from the phase's start, then held for duration_s (its settle time), or a
/// hover of duration_s at the current reference.
struct Phase {
  std::string name;                                      // 1..64 characters (FlightPhase.name)
  std::optional<trajectory::TrajectoryRequest> request;  // trajectory phase
  double duration_s{0.0};  // hover: hold time (s), > 0; trajectory: settle time after it (s), >= 0
};

struct Scenario {
  std::string name;        // 1..64 characters (FlightPhase.scenario)
  std::string deployment;  // deployment file (resolved against the scenario file)
  double timeout_s{900.0};  // wall-time bound of the whole flight (s), > 0
  std::vector<Phase> phases;  // at least one
  // Overrides of the deployment's configs; empty: as the deployment has them.
  std::string vehicle;                  // every component's `vehicle` (absolute path)
  std::optional<std::uint64_t> seed;    // the plant's noise seed
  std::string clock;                    // the deployment's clock: lockstep or realtime
  std::string lockstep;                 // the lockstep protocol's settings laid over the deployment's, flow YAML
  std::optional<std::string> sim_yaml;  // laid over the plant's sim config (sensors, wind, faults), flow YAML
  std::vector<std::string> sets;        // raw COMPONENT.KEY=VALUE overrides
};

/// The scenario of `root` (keys `scenario` and `phases`), its trajectory request files, vehicle and sim
/// overlay loaded and validated.
/// @throws config::ConfigError naming file, line, key path and reason (also inside the files it names).
Scenario load_scenario(const config::ConfigNode& root);
}  // namespace mavstack::scenario
