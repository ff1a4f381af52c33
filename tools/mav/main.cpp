// mav: the mavstack command line.
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/runtime/deployment.hpp"
#include "mavstack/runtime/process.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"
#include "alloc_command.hpp"
#include "cli_args.hpp"
#include "fly_command.hpp"
#include "launch_command.hpp"
#include "record_command.hpp"
#include "report_command.hpp"
#include "replay_command.hpp"
#include "traj_command.hpp"
#include "spawn_self.hpp"
#include "sysid_command.hpp"

namespace {
using mavstack::tools::parse_int_in;
constexpr int kExitConfig = 2;
std::atomic<bool> g_stop{false};

void on_signal(int) { g_stop = true; }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int usage(std::FILE* out, int code) {
  std::fprintf(out,
               "usage: mav <command> [args]\n"
               "  topics [--json]                   every topic: DDS name, type, QoS, nominal rate\n"
               "  fly SCENARIO.yaml [--deploy D.yaml] [--domain N] [--record F.mcap [--compression C]] [--json]  fly a scenario,\n"
               "      print tracking errors\n"
               "  launch DEPLOY.yaml [--host H] [--domain N] [--observers N] [--set C.KEY=V ...]  start a deployment's processes\n"
               "  run PROCESS.yaml [--domain N] [--profile P] [--realtime-priority 0..99] [--cpus 0,1] [--observers N]\n"
               "      [--clock lockstep|realtime] [--lockstep '{retries: 0, ...}']  (the clock of every component)\n"
               "      [--set C.KEY=V ...]  host the components of a process file (--realtime-priority: SCHED_FIFO,\n"
               "      0: normal scheduling; --cpus: the CPUs its threads may run on; --observers: start the components\n"
               "      once every writer has matched N readers of another DDS implementation, e.g. `mav record`)\n"
               "      --set COMPONENT.KEY.PATH=VALUE: YAML value laid over that component's config (* = every component\n"
               "      whose config has KEY), e.g. --set plant.sim.seed=3 --set \"*.vehicle=$PWD/deploy/vehicles/quad_x.yaml\"\n"
               "      (relative paths in VALUE resolve against the overridden config file: give absolute ones)\n"
               "  check FILE.yaml...                validate deployment, process or vehicle files, exit 2 on the first error\n"
               "  demo [--domain N] [--profile P]   two processes: a 1 kHz source and a latency monitor\n"
               "  components                        the component types this build knows\n"
               "  alloc VEHICLE.yaml --accel WX WY WZ --thrust T [--failed i,j] [--json]  rotor speeds for one u_i (Eq. 17)\n"
               "  traj plan REQUEST.yaml [--json]   plan a trajectory request (Sec. IV): summary or exact JSON\n"
               "  sysid --simulate VEHICLE.yaml [--seconds S] [--seed N] [--csv F] [--output F]  identify k (Sec. III-D)\n"
               "  record FILE.mcap [--domain N] [--topics a,b] [--duration S] [--count N] [--compression none|lz4|zstd]\n"
               "      record topics to MCAP (Cyclone DDS; zstd chunks by default; derived Foxglove scene channels)\n"
               "  report FILE.mcap [--json] [--out DIR]  flight report of a recording: tables, plots, index.html\n"
               "  replay FILE.mcap [--topics a,b] [--rate X] [--domain N] [--wait-readers N]  publish a recording again\n"
               "                                    with its timing, X times real time (0: as fast as possible)\n"
               "Environment: MAVSTACK_DOMAIN_ID, MAVSTACK_QOS_FILE, MAVSTACK_LOG_LEVEL.\n");
  return code;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

int cmd_topics(const std::vector<std::string>& args) {
  const bool json = !args.empty() && args[0] == "--json";
  const auto& topics = mavstack::dds::TopicCatalog::builtin().topics();
  if (json) std::printf("[\n");
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const auto& t = topics[i];
    const std::string qos = mavstack::dds::describe_topic_qos(t);
    if (json) {
      std::printf("  {\"topic\": \"%s\", \"dds_name\": \"%s\", \"type\": \"%s\", \"qos_profile\": \"%s\", "
                  "\"qos\": \"%s\", \"rate_hz\": %g, \"from\": \"%s\", \"to\": \"%s\"}%s\n",
                  t.key.c_str(), t.dds_name.c_str(), t.type.c_str(), t.qos_profile.c_str(), json_escape(qos).c_str(),
                  t.rate_hz, json_escape(t.from).c_str(), json_escape(t.to).c_str(), i + 1 < topics.size() ? "," : "");
    } else {
      std::printf("%-22s %-32s %-36s %6g Hz  %-8s %s\n", t.key.c_str(), t.dds_name.c_str(), t.type.c_str(), t.rate_hz,
                  t.qos_profile.c_str(), qos.c_str());
    }
  }
  if (json) std::printf("]\n");
  return 0;
}

bool take_option(std::vector<std::string>* args, const std::string& name, std::string* value) {
  for (std::size_t i = 0; i < args->size(); ++i) {
    if ((*args)[i] == name && i + 1 < args->size()) {
      *value = (*args)[i + 1];
      args->erase(args->begin() + static_cast<long>(i), args->begin() + static_cast<long>(i) + 2);
      return true;
    }
  }
  return false;
}

bool take_domain(std::vector<std::string>* args, int* domain) {
  std::string v;
  if (!take_option(args, "--domain", &v)) return false;
  *domain = parse_int_in("--domain", v, 0, 232);
  return true;
}

int cmd_run(std::vector<std::string> args) {
  int domain = -1;
  take_domain(&args, &domain);
  std::string profile;
  take_option(&args, "--profile", &profile);
  int priority = -1;
  int observers = -1;
  std::vector<int> cpus;
  std::string clock_text, lockstep_text;
  take_option(&args, "--clock", &clock_text);
  take_option(&args, "--lockstep", &lockstep_text);
  try {
    std::string text;
    if (take_option(&args, "--realtime-priority", &text)) priority = parse_int_in("--realtime-priority", text, 0, 99);
    if (take_option(&args, "--observers", &text)) observers = parse_int_in("--observers", text, 0, 16);
    if (take_option(&args, "--cpus", &text)) {
      for (std::size_t start = 0; start <= text.size();) {  // 0,1,...
        const std::size_t comma = std::min(text.find(',', start), text.size());
        cpus.push_back(parse_int_in("--cpus", text.substr(start, comma - start), 0, CPU_SETSIZE - 1));
        start = comma + 1;
      }
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav run: %s\n", e.what());
    return kExitConfig;
  }
  std::vector<mavstack::runtime::ConfigOverride> overrides;
  for (std::string text; take_option(&args, "--set", &text);) {
    try {
      overrides.push_back(mavstack::runtime::parse_override(text));
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "mav run: %s\n", e.what());
      return kExitConfig;
    }
  }
  if (args.size() != 1) return usage(stderr, kExitConfig);
  mavstack::runtime::ProcessSpec spec;
  try {
    spec = mavstack::runtime::load_process_file(args[0], mavstack::runtime::builtin_registry(), overrides);
    mavstack::runtime::check_overrides_applied(overrides, {&spec});
  } catch (const mavstack::config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfig;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav run: %s\n", e.what());
    return kExitConfig;
  }
  if (domain >= 0) spec.domain_id = domain;
  if (!profile.empty()) spec.participant_profile = profile;
  if (priority >= 0) spec.realtime_priority = priority;
  if (!cpus.empty()) spec.cpus = cpus;
  if (observers >= 0) spec.observers = observers;
  try {
    mavstack::runtime::apply_clock_options(clock_text, lockstep_text, &spec.clock);
  } catch (const mavstack::config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfig;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav run: %s\n", e.what());
    return kExitConfig;
  }
  install_signal_handlers();
  try {
    const auto result = mavstack::runtime::run_process(spec, g_stop);
    for (const auto& c : result.components) {
      if (c.health.level >= 2) std::fprintf(stderr, "%s: component '%s' failed: %s\n", spec.name.c_str(),
                                            c.name.c_str(), c.health.message.c_str());
    }
    return result.exit_code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", spec.name.c_str(), e.what());
    return 1;
  }
}

int cmd_check(const std::vector<std::string>& args) {
  if (args.empty()) return usage(stderr, kExitConfig);
  for (const std::string& file : args) {
    try {
      const auto root = mavstack::config::ConfigNode::load_file(file);
      if (root.is_map() && root.has("process")) {
        mavstack::runtime::load_process_spec(root, mavstack::runtime::builtin_registry());
      } else if (root.is_map() && root.has("deployment")) {
        mavstack::runtime::load_deployment(root, mavstack::runtime::builtin_registry());
      } else {
        // The vehicle with its geometry (plugin loaded, failed rotors checked), as the allocator and
        // the simulator will take it.
        mavstack::allocation::GeometryRegistry registry;
        mavstack::allocation::register_builtin_geometries(registry);
        mavstack::allocation::load_allocation_setup(root, &registry);
      }
      std::printf("%s: ok\n", file.c_str());
    } catch (const mavstack::config::ConfigError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return kExitConfig;
    }
  }
  return 0;
}

pid_t spawn(const std::vector<std::string>& argv) { return mavstack::tools::spawn_self(argv, false); }

int cmd_demo(std::vector<std::string> args) {
  int domain = mavstack::dds::default_domain_id();
  take_domain(&args, &domain);
  std::string profile = "mavstack_localhost";
  take_option(&args, "--profile", &profile);
  const std::string dir = std::string(MAVSTACK_SOURCE_DIR) + "/deploy/processes/";
  std::printf("mav demo: two processes on domain %d, one 1 kHz ImuSample stream; the monitor prints rate, losses\n"
              "and one-hop latency (arrival - stamp) once per second.\n", domain);
  std::fflush(stdout);
  install_signal_handlers();
  const std::string d = std::to_string(domain);
  const pid_t monitor = spawn({"mav", "run", dir + "demo_monitor.yaml", "--domain", d, "--profile", profile});
  const pid_t source = spawn({"mav", "run", dir + "demo_source.yaml", "--domain", d, "--profile", profile});
  int failures = 0;
  for (pid_t pid : {source, monitor}) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
      if (g_stop) {
        kill(source, SIGTERM);
        kill(monitor, SIGTERM);
      }
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      ++failures;
      std::fprintf(stderr, "mav demo: %s exited with %d\n", pid == source ? "demo_source" : "demo_monitor",
                   WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
    }
  }
  return failures == 0 ? 0 : 1;
}

int cmd_components() {
  for (const auto& e : mavstack::runtime::builtin_registry().entries()) {
    std::printf("%-20s %s\n", e.type.c_str(), e.description.c_str());
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(stderr, kExitConfig);
  const std::string cmd = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (cmd == "topics") return cmd_topics(args);
    if (cmd == "run") return cmd_run(args);
    if (cmd == "check") return cmd_check(args);
    if (cmd == "demo") return cmd_demo(args);
    if (cmd == "components") return cmd_components();
    if (cmd == "alloc") return mavstack::tools::run_alloc(args);
    if (cmd == "fly") {
      install_signal_handlers();
      return mavstack::tools::run_fly(args, g_stop);
    }
    if (cmd == "launch") {
      install_signal_handlers();
      return mavstack::tools::run_launch(args, g_stop);
    }
    if (cmd == "traj") return mavstack::tools::run_traj(args);
    if (cmd == "sysid") return mavstack::tools::run_sysid(args);
    if (cmd == "record") {
      install_signal_handlers();
      return mavstack::tools::run_record(args, g_stop);
    }
    if (cmd == "replay") { install_signal_handlers(); return mavstack::tools::run_replay(args, g_stop); }
    if (cmd == "report") return mavstack::tools::run_report(args);
    if (cmd == "help" || cmd == "--help" || cmd == "-h") return usage(stdout, 0);
  } catch (const mavstack::config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfig;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mav %s: %s\n", cmd.c_str(), e.what());
    return 1;
  }
  std::fprintf(stderr, "mav: unknown command '%s'\n", cmd.c_str());
  return usage(stderr, kExitConfig);
}
