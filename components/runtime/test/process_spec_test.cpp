// Process files and --set overrides as the runtime loads them, before any participant exists: every
// rejection names its key path and the reason. A registry of one test component type; no DDS entity.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "mavstack/config/config_node.hpp"
#include "mavstack/config/config_test_support.hpp"
#include "mavstack/runtime/component.hpp"
#include "mavstack/runtime/process.hpp"

namespace mavstack::runtime {
namespace {
struct ProbeConfig {
  double gain{1.0};  // > 0
};

ProbeConfig load_probe_config(const config::ConfigNode& node) {
  ProbeConfig c;
  node.reject_unknown_keys({"gain"});
  node.read_optional("gain", &c.gain);
  node.check(c.gain > 0.0, "gain", "must be > 0");
  return c;
}

std::unique_ptr<Component> make_probe(const ComponentContext&, const ProbeConfig&) { return nullptr; }

const ComponentRegistry& probe_registry() {
  static const ComponentRegistry registry = [] {
    ComponentRegistry r;
    r.add("probe", "test component", &load_probe_config, &make_probe);
    return r;
  }();
  return registry;
}

ProcessSpec load(const std::string& yaml, const std::vector<ConfigOverride>& overrides = {}) {
  return load_process_spec(config::ConfigNode::load_string(yaml, "test.yaml"), probe_registry(), overrides);
}

config::ConfigError error_of(const std::string& yaml) {
  return config::config_error_of([](const config::ConfigNode& root) { load_process_spec(root, probe_registry()); },
                                 yaml, "test.yaml");
}

double gain_of(const ComponentSpec& c) { return static_cast<const ProbeConfig*>(c.config.get())->gain; }

// A process file gives the process's keys, its scheduling and each component's validated config.
TEST(ProcessSpec, LoadsProcessKeysSchedulingAndComponentConfigs) {
  const ProcessSpec spec = load(
      "process: {name: p, domain_id: 5, realtime_priority: 20, cpus: [0, 1]}\n"
      "components:\n"
      "  - {name: a, type: probe, config: {gain: 2.5}}\n"
      "  - {name: b, type: probe}\n");
  EXPECT_EQ(spec.name, "p");
  EXPECT_EQ(spec.domain_id, 5);
  EXPECT_EQ(spec.realtime_priority, 20);
  EXPECT_EQ(spec.cpus, (std::vector<int>{0, 1}));
  ASSERT_EQ(spec.components.size(), 2u);
  EXPECT_EQ(spec.components[0].name, "a");
  EXPECT_EQ(spec.components[0].type, "probe");
  EXPECT_EQ(gain_of(spec.components[0]), 2.5);
  EXPECT_EQ(gain_of(spec.components[1]), ProbeConfig{}.gain) << "no config: the defaults";
}

// Scheduling keys out of range are rejected naming the key: priority 0..99, a non-empty list of CPUs.
TEST(ProcessSpec, RejectsSchedulingOutOfRangeNamingTheKey) {
  const std::string components = "components: [{name: a, type: probe}]\n";
  config::ConfigError e = error_of("process: {name: p, realtime_priority: 100}\n" + components);
  EXPECT_EQ(e.key_path(), "process.realtime_priority");
  EXPECT_EQ(e.reason(), "must be in 0..99 (0: normal scheduling, 1..99: SCHED_FIFO priority)");
  e = error_of("process: {name: p, cpus: []}\n" + components);
  EXPECT_EQ(e.key_path(), "process.cpus");
  EXPECT_EQ(e.reason(), "expected a non-empty list of CPU numbers (leave the key out for any CPU)");
  e = error_of("process: {name: p, cpus: [0, -1]}\n" + components);
  EXPECT_EQ(e.key_path(), "process.cpus");
  EXPECT_EQ(e.reason(), "CPU -1 is not a CPU number");
}

// Component errors name the component's entry: an unknown type lists the known ones, a bad config value
// is reported at its key inside the entry.
TEST(ProcessSpec, RejectsUnknownTypesAndBadConfigsNamingTheEntry) {
  config::ConfigError e = error_of("process: {name: p}\ncomponents: [{name: a, type: prob}]\n");
  EXPECT_EQ(e.key_path(), "components[0].type");
  EXPECT_EQ(e.reason(), "unknown component type 'prob' (known: probe)");
  e = error_of("process: {name: p}\ncomponents: [{name: a, type: probe}, {name: a, type: probe}]\n");
  EXPECT_EQ(e.key_path(), "components[1].name");
  EXPECT_EQ(e.reason(), "component name 'a' is used twice");
  e = error_of("process: {name: p}\ncomponents: [{name: a, type: probe, config: {gain: -1}}]\n");
  EXPECT_EQ(e.key_path(), "components[0].config.gain");
  EXPECT_EQ(e.reason(), "must be > 0");
}

// --set COMPONENT.KEY[.KEY...]=VALUE: split at the first '=', the dots before it; anything else is
// rejected with the text and the expected form.
TEST(ConfigOverride, ParsesComponentKeysAndValueAndRejectsOtherForms) {
  const ConfigOverride o = parse_override("a.wind.mean=[2, 0, 0]");
  EXPECT_EQ(o.component, "a");
  EXPECT_EQ(o.keys, (std::vector<std::string>{"wind", "mean"}));
  EXPECT_EQ(o.value, "[2, 0, 0]");
  EXPECT_EQ(o.text, "a.wind.mean=[2, 0, 0]");
  const std::string form = " (expected COMPONENT.KEY[.KEY...]=VALUE)";
  for (const auto& [text, why] : std::vector<std::pair<std::string, std::string>>{
           {"a.gain", "no '='"}, {"a=1", "no key after the component name"}, {"a.gain=", "empty value"},
           {"a.ga in=1", "'ga in' is not a name"}}) {
    try {
      parse_override(text);
      ADD_FAILURE() << "accepted " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "--set " + text + ": " + why + form);
    }
  }
}

// An override reaches the component it names (or, for `*`, every component whose config has the key)
// before validation, is recorded on it, and one that reached no component is an error naming the choices.
TEST(ConfigOverride, AppliesBeforeValidationAndAnUnusedOneIsAnError) {
  const std::string yaml =
      "process: {name: p}\ncomponents: [{name: a, type: probe, config: {gain: 2}}, {name: b, type: probe}]\n";
  const std::vector<ConfigOverride> named{parse_override("b.gain=3")};
  const ProcessSpec spec = load(yaml, named);
  EXPECT_EQ(gain_of(spec.components[0]), 2.0);
  EXPECT_EQ(gain_of(spec.components[1]), 3.0);
  EXPECT_EQ(spec.components[1].overrides, (std::vector<std::string>{"b.gain=3"}));
  EXPECT_NO_THROW(check_overrides_applied(named, {&spec}));

  const ProcessSpec starred = load(yaml, {parse_override("*.gain=4")});
  EXPECT_EQ(gain_of(starred.components[0]), 4.0);
  EXPECT_EQ(gain_of(starred.components[1]), ProbeConfig{}.gain) << "b's config has no gain key";

  EXPECT_THROW(load(yaml, {parse_override("a.gain=-1")}), config::ConfigError) << "validated after the override";
  try {
    check_overrides_applied({parse_override("c.gain=1")}, {&spec});
    ADD_FAILURE() << "no error for an override of no component";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--set c.gain=1: no component named 'c' (components: a, b)");
  }
}
}  // namespace
}  // namespace mavstack::runtime
