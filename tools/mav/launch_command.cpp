#include "launch_command.hpp"

#include "cli_args.hpp"
#include "spawn_self.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "mavstack/builtin/builtin.hpp"
#include "mavstack/common/clock.hpp"
#include "mavstack/common/scheduling.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/status.h"
#include "mavstack/runtime/deployment.hpp"
#include "mavstack/runtime/lockstep.hpp"

namespace mavstack::tools {
namespace {
constexpr int kExitConfig = 2;

struct Child {
  const runtime::DeployedProcess* process;
  pid_t pid{-1};
  int restarts{0};
  bool done{false};
};

std::string components_of(const runtime::ProcessSpec& spec) {
  std::string s;
  for (const auto& c : spec.components) s += (s.empty() ? "" : ", ") + c.name + " (" + c.type + ")";
  return s;
}

pid_t spawn_process(const runtime::DeployedProcess& p, int domain, int observers) {
  std::vector<std::string> argv{"mav", "run", p.file, "--domain", std::to_string(domain)};
  if (observers > 0) {
    argv.push_back("--observers");
    argv.push_back(std::to_string(observers));
  }
  // The clock as the deployment resolved it (process file, deployment, command line): every process the same.
  argv.push_back("--clock");
  argv.push_back(runtime::to_string(p.spec.clock.mode));
  argv.push_back("--lockstep");
  argv.push_back(runtime::lockstep_flow_yaml(p.spec.clock.lockstep));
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
  return spawn_self(argv, true);
}

std::string exit_text(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + std::to_string(WTERMSIG(status));
  return "ended";
}
}  // namespace

int run_launch(const std::vector<std::string>& in, const std::atomic<bool>& stop) {
  std::vector<std::string> args = in;
  std::string host, domain_text, observers_text, clock_text;
  std::vector<std::string> lockstep_texts;  // laid over the deployment's in order (a scenario's, then --lockstep)
  std::vector<runtime::ConfigOverride> overrides;
  for (std::size_t i = 0; i + 1 < args.size();) {
    if (args[i] == "--host" || args[i] == "--domain" || args[i] == "--set" || args[i] == "--observers" ||
        args[i] == "--clock" || args[i] == "--lockstep") {
      if (args[i] == "--lockstep") {
        lockstep_texts.push_back(args[i + 1]);
      } else if (args[i] == "--set") {
        try {
          overrides.push_back(runtime::parse_override(args[i + 1]));
        } catch (const std::invalid_argument& e) {
          std::fprintf(stderr, "mav launch: %s\n", e.what());
          return kExitConfig;
        }
      } else {
        (args[i] == "--host"     ? host
         : args[i] == "--domain" ? domain_text
         : args[i] == "--clock"  ? clock_text
                                 : observers_text) = args[i + 1];
      }
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
    } else {
      ++i;
    }
  }
  if (args.size() != 1) {
    std::fprintf(stderr, "usage: mav launch DEPLOY.yaml [--host NAME] [--domain N] [--observers N] "
                         "[--set COMPONENT.KEY=VALUE ...] [--clock lockstep|realtime] [--lockstep '{retries: 0, ...}']\n");
    return kExitConfig;
  }
  int observers = 0;
  try {
    if (!observers_text.empty()) observers = parse_int_in("--observers", observers_text, 0, 16);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav launch: %s\n", e.what());
    return kExitConfig;
  }
  runtime::Deployment deployment;
  try {
    deployment = runtime::load_deployment_file(args[0], runtime::builtin_registry(), overrides);
    std::vector<const runtime::ProcessSpec*> specs;
    for (const auto& p : deployment.processes) specs.push_back(&p.spec);
    runtime::check_overrides_applied(overrides, specs);
    for (auto& p : deployment.processes) {
      runtime::apply_clock_options(clock_text, "", &p.spec.clock);
      for (const auto& t : lockstep_texts) runtime::apply_clock_options("", t, &p.spec.clock);
    }
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfig;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav launch: %s\n", e.what());
    return kExitConfig;
  }
  int domain = deployment.domain_id >= 0 ? deployment.domain_id : dds::default_domain_id();
  if (!domain_text.empty()) domain = std::stoi(domain_text);

  std::vector<Child> children;
  for (const auto& p : deployment.processes) {
    if (host.empty() || p.host == host) children.push_back(Child{&p});
  }
  if (children.empty()) {
    std::fprintf(stderr, "mav launch: no process of %s runs on host '%s'\n", deployment.file.c_str(), host.c_str());
    return kExitConfig;
  }

  // The launcher's own participant: it sees each process's first heartbeat before starting the late ones.
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "launcher_" + deployment.name;
  dds::Participant participant(o);
  std::mutex m;
  std::set<std::string> reported;
  dds::Reader<msg::ComponentStatus> status(participant, "status", [&](const msg::ComponentStatus& s, const dds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(m);
    reported.insert(s.process_name().to_string());
  });

  std::fprintf(stderr, "[info] [launch] %s: %zu process(es) on domain %d\n", deployment.name.c_str(), children.size(), domain);
  for (Child& c : children) {
    if (c.process->start == runtime::StartOrder::kImmediately) c.pid = spawn_process(*c.process, domain, observers);
  }
  const std::uint64_t discovery_deadline =
      clock::now_ns() + static_cast<std::uint64_t>(deployment.discovery_timeout_s * 1e9);
  bool late_started = false;
  int exit_code = 0;
  std::string failure;
  bool stopping = false;

  const auto stop_all = [&](int sig) {
    for (Child& c : children) {
      if (c.pid > 0 && !c.done) kill(c.pid, sig);
    }
  };

  while (true) {
    if (stop.load() && !stopping) {
      stopping = true;
      std::fprintf(stderr, "[info] [launch] stopping\n");
      stop_all(SIGTERM);
    }
    if (!late_started && !stopping) {
      bool all = true;
      {
        std::lock_guard<std::mutex> lock(m);
        for (const Child& c : children) {
          if (c.process->start == runtime::StartOrder::kImmediately && !c.done && reported.count(c.process->spec.name) == 0) all = false;
        }
      }
      if (all || clock::now_ns() > discovery_deadline) {
        if (!all) std::fprintf(stderr, "[warn] [launch] not every process reported within %.0f s; starting the rest\n",
                               deployment.discovery_timeout_s);
        for (Child& c : children) {
          if (c.process->start == runtime::StartOrder::kAfterDiscovery) c.pid = spawn_process(*c.process, domain, observers);
        }
        late_started = true;
      }
    }
    int status_code = 0;
    const pid_t pid = waitpid(-1, &status_code, WNOHANG);
    if (pid > 0) {
      for (Child& c : children) {
        if (c.pid != pid) continue;
        const bool clean = WIFEXITED(status_code) && WEXITSTATUS(status_code) == 0;
        const std::string what = "process '" + c.process->spec.name + "' [" + components_of(c.process->spec) + "] " +
                                 exit_text(status_code);
        if (clean || stopping) {
          c.done = true;
          std::fprintf(stderr, "[info] [launch] %s\n", what.c_str());
        } else if (c.process->restart == runtime::RestartPolicy::kOnFailure && c.restarts < c.process->max_restarts) {
          ++c.restarts;
          std::fprintf(stderr, "[warn] [launch] %s; restart %d of %d\n", what.c_str(), c.restarts, c.process->max_restarts);
          // Without the observer wait: the vehicle needs the component back now, the recorder can miss a sample.
          c.pid = spawn_process(*c.process, domain, 0);
        } else {
          c.done = true;
          failure = what;
          exit_code = 1;
          std::fprintf(stderr, "[error] [launch] %s; stopping the deployment\n", what.c_str());
          stopping = true;
          stop_all(SIGTERM);
        }
      }
    }
    bool all_done = true;
    for (const Child& c : children) all_done = all_done && (c.done || c.pid < 0);
    if (all_done && (late_started || stopping)) break;
    if (pid <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (exit_code != 0) std::fprintf(stderr, "mav launch: %s\n", failure.c_str());
  return exit_code;
}
}  // namespace mavstack::tools
