#pragma once
// A process file: one participant, the components it hosts and their configs. Loaded and validated
// completely (every component config included) before the participant is created.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "mavstack/config/config_node.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::runtime {
/// One `--set COMPONENT.KEY.PATH=VALUE` (as in `mav run`, `mav launch`, scenario files): VALUE is YAML
/// (a scalar, [a, list] or {a: map}) laid over the component's config at KEY.PATH, before validation.
/// COMPONENT `*` means every component whose config has the first key.
struct ConfigOverride {
  std::string component;
  std::vector<std::string> keys;
  std::string value;
  std::string text;  // as given: errors in VALUE name it as their source
};
/// @throws std::invalid_argument (naming the text) unless it is COMPONENT.KEY[.KEY...]=VALUE.
ConfigOverride parse_override(const std::string& text);
/// The overrides that apply to component `name` whose config is `config`, laid over it in order.
config::ConfigNode apply_overrides(const config::ConfigNode& config, const std::string& name,
                                   const std::vector<ConfigOverride>& overrides, std::vector<std::string>* applied);

struct ComponentSpec {
  std::string name;  // instance name, unique in the process
  std::string type;  // registry type
  std::shared_ptr<const void> config;  // validated, type-specific
  // The type's entry; it keeps the process's registry alive when that has plugin types.
  std::shared_ptr<const ComponentRegistry::Entry> entry;
  std::vector<std::string> overrides;  // texts of the ConfigOverrides applied to it
};

struct ProcessSpec {
  std::string file;
  std::string name;
  int domain_id{-1};  // -1: default (MAVSTACK_DOMAIN_ID or 0)
  std::string participant_profile{"mavstack_localhost"};
  std::string qos_file;        // empty: default
  // Component plugin libraries (process.plugins, resolved with paths::resolve_plugin), loaded into a copy of
  // the registry given to load_process_spec before the components are read: their types are this file's.
  std::vector<std::string> plugins;
  double duration_s{0.0};      // 0: until a signal, or until every component has finished
  double status_period_s{0.5}; // ComponentStatus heartbeat period
  int realtime_priority{0};    // SCHED_FIFO priority 1..99 of every thread (DDS's too); 0: normal scheduling
  std::vector<int> cpus;       // CPUs every thread may run on; empty: any
  // Readers of another DDS implementation (the Cyclone DDS recorder of `mav fly --record`) that every
  // writer on a catalog topic must have matched before the components start (up to 10 s, then a warning):
  // an observer that has matched a writer still misses its samples until the writer has matched it. The
  // converse is not waited for (a writer cannot see it): an observer that has not matched the writer yet
  // drops its samples too.
  int observers{0};
  ClockSettings clock;         // `clock:` and `lockstep:`; every component reads it from its context
  std::vector<ComponentSpec> components;
};

/// @throws config::ConfigError naming file, line and key path (process.plugins[i] for a library that does
/// not load, lacks the entry point or has another ABI version).
ProcessSpec load_process_spec(const config::ConfigNode& root, const ComponentRegistry& registry,
                              const std::vector<ConfigOverride>& overrides = {});
ProcessSpec load_process_file(const std::string& path, const ComponentRegistry& registry,
                              const std::vector<ConfigOverride>& overrides = {});
/// @throws std::invalid_argument naming the first override that applied to no component of `specs`.
void check_overrides_applied(const std::vector<ConfigOverride>& overrides, const std::vector<const ProcessSpec*>& specs);

struct ComponentReport {
  std::string name;
  std::string type;
  ComponentHealth health;
};

struct ProcessResult {
  int exit_code{0};
  std::vector<ComponentReport> components;
};

/// Which of the scheduling keys a file gave.
struct SchedulingKeys {
  bool realtime_priority{false};
  bool cpus{false};
};
/// Reads the optional `realtime_priority` and `cpus` keys of `node` (a process file's `process:` or a
/// deployment entry) into `spec`. @throws config::ConfigError.
SchedulingKeys read_scheduling(const config::ConfigNode& node, ProcessSpec* spec);
/// Runs the process until `stop` becomes true, the duration passes, or all components finished.
/// Creates exactly one participant. @throws std::runtime_error if DDS entities cannot be created.
ProcessResult run_process(const ProcessSpec& spec, const std::atomic<bool>& stop);
}  // namespace mavstack::runtime
