#include "mavstack/scenario/scenario_overrides.hpp"

#include <stdexcept>

namespace mavstack::scenario {
std::vector<std::string> clock_mode_overrides(const std::string& mode, const DeployedComponent& c) {
  if (mode.empty()) return {};
  const bool lockstep = mode == "lockstep";
  if (c.type == "plant") return {c.name + ".mode=" + mode};
  if (c.type == "rate_controller") return {c.name + ".trigger=" + std::string(lockstep ? "command" : "imu")};
  if (c.type == "estimator") return {c.name + ".ordered_inputs=" + std::string(lockstep ? "true" : "false")};
  return {};
}

std::vector<std::string> deployment_overrides(const Scenario& s, const std::vector<DeployedComponent>& components,
                                              bool recording) {
  std::vector<std::string> sets;
  bool plant = false;
  for (const DeployedComponent& c : components) {
    if (c.type == "plant") {
      plant = true;
      sets.push_back(c.name + ".wait_for_truth_readers=1");
      if (recording) sets.push_back(c.name + ".extra_readers=1");
      if (s.seed) sets.push_back(c.name + ".sim.seed=" + std::to_string(*s.seed));
      if (s.sim_yaml) sets.push_back(c.name + ".sim=" + *s.sim_yaml);
    }
    const std::vector<std::string> mode = clock_mode_overrides(s.mode, c);
    sets.insert(sets.end(), mode.begin(), mode.end());
  }
  if (!plant && (s.seed || !s.mode.empty() || s.sim_yaml)) {
    throw std::invalid_argument("scenario sets seed, mode or sim, but " + s.deployment + " has no plant");
  }
  if (!s.vehicle.empty()) sets.push_back("*.vehicle=" + s.vehicle);
  sets.insert(sets.end(), s.sets.begin(), s.sets.end());
  return sets;
}
}  // namespace mavstack::scenario
