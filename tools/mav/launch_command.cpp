#include "launch_command.hpp"

#include <cstdio>

#include "mavstack/builtin/builtin.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/common/scheduling.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/status.h"
#include "mavstack/runtime/deployment.hpp"
#include "mavstack/runtime/lockstep.hpp"
#include "mavstack/runtime/supervisor.hpp"
#include "cli_args.hpp"
#include "spawn_self.hpp"

namespace mavstack::tools {
namespace {
std::string components_of(const runtime::ProcessSpec& spec) {
  std::string s;
  for (const auto& c : spec.components) s += (s.empty() ? "" : ", ") + c.name + " (" + c.type + ")";
  return s;
}

// `mav run` of the process file with the deployment's domain, scheduling and overrides.
std::vector<std::string> run_arguments(const runtime::DeployedProcess& p, int domain, int observers) {
  std::vector<std::string> argv{"mav", "run", p.file, "--domain", std::to_string(domain)};
  // The clock as the deployment resolved it (process file, deployment, command line): every process the same.
  argv.insert(argv.end(), {"--clock", runtime::to_string(p.spec.clock.mode), "--lockstep",
                           runtime::lockstep_flow_yaml(p.spec.clock.lockstep)});
  if (observers > 0) {
    argv.push_back("--observers");
    argv.push_back(std::to_string(observers));
  }
  if (p.scheduling.realtime_priority) {
    argv.push_back("--realtime-priority");
    argv.push_back(std::to_string(p.spec.realtime_priority));
  }
  if (p.scheduling.cpus) {
    argv.push_back("--cpus");
    argv.push_back(scheduling::cpu_list(p.spec.cpus));
  }
  for (const auto& c : p.spec.components) {
    for (const auto& o : c.overrides) {  // each process gets the overrides of its own components
      argv.push_back("--set");
      argv.push_back(o);
    }
  }
  return argv;
}

int usage() {
  std::fprintf(stderr, "usage: mav launch DEPLOY.yaml [--host NAME] [--domain N] [--observers N] "
                       "[--set COMPONENT.KEY=VALUE ...]\n"
                       "           [--clock lockstep|realtime] [--lockstep '{retries: 0, ...}' ...]\n");
  return kExitUsage;
}
}  // namespace

int run_launch(const std::vector<std::string>& args, const std::atomic<bool>& stop) {
  std::string host, domain_text, observers_text, clock_text;
  std::vector<std::string> set_texts;
  std::vector<std::string> lockstep_texts;  // laid over the deployment's in order (a scenario's, then --lockstep)
  std::vector<std::string> files;
  try {
    files = ArgParser()
                .value("--host", &host)
                .value("--domain", &domain_text)
                .value("--observers", &observers_text)
                .values("--set", &set_texts)
                .value("--clock", &clock_text)
                .values("--lockstep", &lockstep_texts)
                .parse(args);
  } catch (const UsageError&) {
    return usage();
  }
  std::vector<runtime::ConfigOverride> overrides;
  int observers = 0;
  try {
    for (const std::string& t : set_texts) overrides.push_back(runtime::parse_override(t));
    if (files.size() != 1) return usage();
    if (!observers_text.empty()) observers = parse_int_in("--observers", observers_text, 0, 16);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav launch: %s\n", e.what());
    return kExitUsage;
  }
  runtime::Deployment deployment;
  try {
    deployment = runtime::load_deployment_file(files[0], runtime::builtin_registry(), overrides);
    std::vector<const runtime::ProcessSpec*> specs;
    for (const auto& p : deployment.processes) specs.push_back(&p.spec);
    runtime::check_overrides_applied(overrides, specs);
    for (auto& p : deployment.processes) runtime::apply_clock_options(clock_text, lockstep_texts, &p.spec.clock);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav launch: %s\n", e.what());
    return kExitUsage;
  }
  int domain = deployment.domain_id >= 0 ? deployment.domain_id : dds::default_domain_id();
  try {
    if (!domain_text.empty()) domain = parse_domain(domain_text);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav launch: %s\n", e.what());
    return kExitUsage;
  }

  std::vector<runtime::SupervisedProcess> processes;
  for (const auto& p : deployment.processes) {
    if (!host.empty() && p.host != host) continue;
    runtime::SupervisedProcess s;
    s.name = p.spec.name;
    s.label = "process '" + p.spec.name + "' [" + components_of(p.spec) + "]";
    s.executable = kSelfExe;
    s.argv = run_arguments(p, domain, observers);
    // Without the observer wait: the vehicle needs the component back now, the recorder can miss a sample.
    s.restart_argv = run_arguments(p, domain, 0);
    s.restart = p.restart;
    s.max_restarts = p.max_restarts;
    s.restart_window_s = p.restart_window_s;
    s.restart_backoff_s = p.restart_backoff_s;
    s.restart_backoff_max_s = p.restart_backoff_max_s;
    s.start = p.start;
    processes.push_back(std::move(s));
  }
  if (processes.empty()) {
    std::fprintf(stderr, "mav launch: no process of %s runs on host '%s'\n", deployment.file.c_str(), host.c_str());
    return kExitUsage;
  }

  runtime::SupervisorOptions options;
  options.discovery_timeout_s = deployment.discovery_timeout_s;
  const std::size_t count = processes.size();
  runtime::Supervisor supervisor(std::move(processes), options, [](log::Level level, const std::string& text) {
    std::fprintf(stderr, "[%s] [launch] %s\n", log::level_name(level), text.c_str());
  });
  // The launcher's own participant: it sees each process's first heartbeat before starting the late ones.
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "launcher_" + deployment.name;
  dds::Participant participant(o);
  dds::Reader<msg::ComponentStatus> status(participant, "status", [&](const msg::ComponentStatus& s, const dds::SampleInfo&) {
    supervisor.reported(s.process_name().to_string());
  });

  std::fprintf(stderr, "[info] [launch] %s: %zu process(es) on domain %d\n", deployment.name.c_str(), count, domain);
  const runtime::SupervisorResult result = supervisor.run(stop);
  if (result.exit_code != 0) std::fprintf(stderr, "mav launch: %s\n", result.failure.c_str());
  return result.exit_code;
}
}  // namespace mavstack::tools
