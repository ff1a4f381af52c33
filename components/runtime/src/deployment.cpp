#include "mavstack/runtime/deployment.hpp"

#include <filesystem>
#include <set>

#include "mavstack/config/config_node.hpp"

namespace mavstack::runtime {
Deployment load_deployment(const config::ConfigNode& root, const ComponentRegistry& registry,
                           const std::vector<ConfigOverride>& overrides) {
  root.reject_unknown_keys({"deployment", "processes"});
  Deployment d;
  d.file = root.file();
  const config::ConfigNode head = root.child("deployment");
  head.reject_unknown_keys({"name", "domain_id", "discovery_timeout_s", "clock", "lockstep"});
  d.name = head.read_required<std::string>("name");
  head.read_optional("domain_id", &d.domain_id);
  head.check(d.domain_id >= -1 && d.domain_id <= 232, "domain_id", "must be in 0..232");
  head.read_optional("discovery_timeout_s", &d.discovery_timeout_s);
  head.check(d.discovery_timeout_s > 0.0, "discovery_timeout_s", "must be > 0");
  const config::ConfigNode list = root.child("processes");
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a non-empty list of processes");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const config::ConfigNode p = list.at(i);
    p.reject_unknown_keys({"file", "host", "restart", "max_restarts", "restart_window_s", "restart_backoff_s",
                           "restart_backoff_max_s", "start", "realtime_priority", "cpus"});
    DeployedProcess dp;
    dp.file = p.read_required<std::string>("file");
    dp.file = root.resolve_path(dp.file);
    p.read_optional("host", &dp.host);
    std::string restart = "on-failure";
    p.read_optional("restart", &restart);
    p.check(restart == "never" || restart == "on-failure", "restart", "expected never or on-failure, got '" + restart + "'");
    dp.restart = restart == "never" ? RestartPolicy::kNever : RestartPolicy::kOnFailure;
    p.read_optional("max_restarts", &dp.max_restarts);
    p.check(dp.max_restarts >= 0, "max_restarts", "must be >= 0");
    p.read_optional_in_range("restart_window_s", &dp.restart_window_s, 0.0, 86400.0, "s");
    p.read_optional_in_range("restart_backoff_s", &dp.restart_backoff_s, 0.0, 60.0, "s");
    p.read_optional_in_range("restart_backoff_max_s", &dp.restart_backoff_max_s, 0.0, 600.0, "s");
    p.check(dp.restart_backoff_max_s >= dp.restart_backoff_s, "restart_backoff_max_s", "must be >= restart_backoff_s");
    std::string start = "immediately";
    p.read_optional("start", &start);
    p.check(start == "immediately" || start == "after_discovery", "start",
            "expected immediately or after_discovery, got '" + start + "'");
    dp.start = start == "immediately" ? StartOrder::kImmediately : StartOrder::kAfterDiscovery;
    dp.spec = load_process_file(dp.file, registry, overrides);
    dp.scheduling = read_scheduling(p, &dp.spec);
    read_clock_settings(head, &dp.spec.clock);  // the deployment's clock, where it gives one, for every process
    if (!d.processes.empty() && dp.spec.clock.mode != d.processes.front().spec.clock.mode) {
      p.fail("process '" + dp.spec.name + "' runs on the " + to_string(dp.spec.clock.mode) + " clock, '" +
             d.processes.front().spec.name + "' on the " + to_string(d.processes.front().spec.clock.mode) +
             " clock: set `clock:` once under `deployment:`");
    }
    p.check(names.insert(dp.spec.name).second, "file", "process name '" + dp.spec.name + "' is used twice");
    d.processes.push_back(std::move(dp));
  }
  return d;
}

Deployment load_deployment_file(const std::string& path, const ComponentRegistry& registry,
                                const std::vector<ConfigOverride>& overrides) {
  return load_deployment(config::ConfigNode::load_file(path), registry, overrides);
}
}  // namespace mavstack::runtime
