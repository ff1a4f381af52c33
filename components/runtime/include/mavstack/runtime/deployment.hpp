#pragma once
// A deployment file: which process files run, on which host, with which restart policy and start order.
// Every process file it names is loaded and validated (component configs included) before anything starts.
#include <string>
#include <vector>

#include "mavstack/runtime/process.hpp"

namespace mavstack::runtime {
enum class RestartPolicy { kNever, kOnFailure };
enum class StartOrder {
  kImmediately,     // started at once
  kAfterDiscovery,  // started once every immediate process of this host has reported on the status topic
};

struct DeployedProcess {
  std::string file;            // process file (absolute or relative to the deployment file, resolved)
  std::string host{"local"};   // --host NAME starts only the processes of that host
  // on-failure by default (a crashed component comes back); the budget and backoff as SupervisedProcess's.
  RestartPolicy restart{RestartPolicy::kOnFailure};
  int max_restarts{3};             // within restart_window_s
  double restart_window_s{60.0};
  double restart_backoff_s{0.05};  // before the first restart in the window, doubled for each further one
  double restart_backoff_max_s{2.0};
  StartOrder start{StartOrder::kImmediately};
  SchedulingKeys scheduling;    // the keys this entry overrides in the process file
  ProcessSpec spec;            // the loaded process file (realtime_priority, cpus as the deployment says)
};

struct Deployment {
  std::string file;
  std::string name;
  int domain_id{-1};                 // -1: default; passed to every process
  double discovery_timeout_s{20.0};  // wait for the immediate processes' first status at most this long
  // `clock:` and `lockstep:` under `deployment:` are laid over every process file's (one clock for all).
  std::vector<DeployedProcess> processes;
};

/// @throws config::ConfigError naming file, line and key (also for errors inside the process files).
/// `overrides` are applied to the components they name (see ConfigOverride); check_overrides_applied()
/// tells whether each found one.
Deployment load_deployment(const config::ConfigNode& root, const ComponentRegistry& registry,
                           const std::vector<ConfigOverride>& overrides = {});
Deployment load_deployment_file(const std::string& path, const ComponentRegistry& registry,
                                const std::vector<ConfigOverride>& overrides = {});
}  // namespace mavstack::runtime
