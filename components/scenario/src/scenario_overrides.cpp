#include "mavstack/scenario/scenario_overrides.hpp"

#include <stdexcept>

namespace mavstack::scenario {
std::vector<std::string> clock_arguments(const Scenario& s) {
  std::vector<std::string> args;
  if (!s.clock.empty()) args.insert(args.end(), {"--clock", s.clock});
  if (!s.lockstep.empty()) args.insert(args.end(), {"--lockstep", s.lockstep});
  return args;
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
  }
  if (!plant && (s.seed || s.sim_yaml)) {
    throw std::invalid_argument("scenario sets seed or sim, but " + s.deployment + " has no plant");
  }
  if (!s.vehicle.empty()) sets.push_back("*.vehicle=" + s.vehicle);
  sets.insert(sets.end(), s.sets.begin(), s.sets.end());
  return sets;
}
}  // namespace mavstack::scenario
