#pragma once
// A process file: one participant, the components it hosts and their configs. Loaded and validated
// completely (every component config included) before the participant is created.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "mavstack/runtime/component.hpp"

namespace mavstack::runtime {
struct ComponentSpec {
  std::string name;  // instance name, unique in the process
  std::string type;  // registry type
  std::shared_ptr<const void> config;  // validated, type-specific
  const ComponentRegistry::Entry* entry{nullptr};
};

struct ProcessSpec {
  std::string file;
  std::string name;
  int domain_id{-1};  // -1: default (MAVSTACK_DOMAIN_ID or 0)
  std::string participant_profile{"mavstack_localhost"};
  std::string qos_file;        // empty: default
  double duration_s{0.0};      // 0: until a signal, or until every component has finished
  double status_period_s{0.5}; // ComponentStatus heartbeat period
  std::vector<ComponentSpec> components;
};

/// @throws config::ConfigError naming file, line and key path.
ProcessSpec load_process_spec(const config::ConfigNode& root, const ComponentRegistry& registry);
ProcessSpec load_process_file(const std::string& path, const ComponentRegistry& registry);

struct ComponentReport {
  std::string name;
  std::string type;
  ComponentHealth health;
};

struct ProcessResult {
  int exit_code{0};
  std::vector<ComponentReport> components;
};

/// Runs the process until `stop` becomes true, the duration passes, or all components finished.
/// Creates exactly one participant. @throws std::runtime_error if DDS entities cannot be created.
ProcessResult run_process(const ProcessSpec& spec, const std::atomic<bool>& stop);
}  // namespace mavstack::runtime
