// A component plugin for the registry tests: one type, 'plugin_probe', that takes {answer: int}.
#include <memory>

#include "mavstack/config/config_node.hpp"
#include "mavstack/runtime/component.hpp"

namespace {
struct ProbeConfig {
  int answer{0};
};

ProbeConfig load_probe(const mavstack::config::ConfigNode& node) {
  ProbeConfig c;
  node.reject_unknown_keys({"answer"});
  node.read_optional("answer", &c.answer);
  return c;
}

class Probe : public mavstack::runtime::Component {};

std::unique_ptr<mavstack::runtime::Component> make_probe(const mavstack::runtime::ComponentContext&,
                                                         const ProbeConfig&) {
  return std::make_unique<Probe>();
}

void register_probe(mavstack::runtime::ComponentRegistry& registry) {
  registry.add("plugin_probe", "registry test type", &load_probe, &make_probe);
}
}  // namespace

MAVSTACK_COMPONENT_PLUGIN(register_probe)
