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
#include "mavstack/builtin/builtin.hpp"
#include "mavstack/common/json_writer.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/dds/topic_catalog.hpp"
#include "mavstack/runtime/deployment.hpp"
#include "mavstack/runtime/lockstep.hpp"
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
using mavstack::tools::ArgParser;
using mavstack::tools::kExitUsage;
using mavstack::tools::parse_domain;
using mavstack::tools::parse_int_in;
using mavstack::tools::parse_int_list;
using mavstack::tools::UsageError;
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
               "  fly SCENARIO.yaml [--deploy D.yaml] [--domain N] [--record F.mcap [--compression C]] [--json]\n"
               "      [--lockstep '{...}']  fly a scenario, print tracking errors\n"
               "  launch DEPLOY.yaml [--host H] [--domain N] [--observers N] [--set C.KEY=V ...] [--clock C] [--lockstep '{...}']\n"
               "      start a deployment's processes\n"
               "  run PROCESS.yaml [--domain N] [--profile P] [--realtime-priority 0..99] [--cpus 0,1] [--observers N]\n"
               "      [--clock C] [--lockstep '{...}'] [--set C.KEY=V ...]  host the components of a process file\n"
               "      (--clock lockstep|realtime: the clock every component reads; --lockstep '{timeout_s: 0.05,\n"
               "      retries: 1, fallback_after_s: 1, give_up_s: 5}': the lockstep protocol, docs/ARCHITECTURE.md;\n"
               "      --realtime-priority: SCHED_FIFO,\n"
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
               "Environment: MAVSTACK_DOMAIN_ID, MAVSTACK_QOS_FILE, MAVSTACK_LOG_LEVEL, MAVSTACK_DATA_DIR (default:\n"
               "  share/mavstack of the installation), MAVSTACK_PLUGIN_PATH (folders searched for plugin libraries).\n");
  return code;
}

// Positional arguments of a command that has only options: any is bad usage.
void no_positional(const std::vector<std::string>& positional) {
  if (!positional.empty()) throw UsageError("unexpected argument '" + positional[0] + "'");
}

int cmd_topics(const std::vector<std::string>& args) {
  bool json = false;
  no_positional(ArgParser().flag("--json", &json).parse(args));
  const auto& topics = mavstack::dds::TopicCatalog::builtin().topics();
  if (json) {
    mavstack::json::JsonWriter w;
    w.begin_array();
    for (const auto& t : topics) {
      w.line_break("  ").begin_object().key("topic").string(t.key).key("dds_name").string(t.dds_name);
      w.key("type").string(t.type).key("qos_profile").string(t.qos_profile);
      w.key("qos").string(mavstack::dds::describe_topic_qos(t)).key("rate_hz").number(t.rate_hz, "%g");
      w.key("from").string(t.from).key("to").string(t.to).end_object();
    }
    w.line_break().end_array();
    std::printf("%s\n", w.text().c_str());
    return 0;
  }
  for (const auto& t : topics) {
    std::printf("%-22s %-32s %-36s %6g Hz  %-8s %s\n", t.key.c_str(), t.dds_name.c_str(), t.type.c_str(), t.rate_hz,
                t.qos_profile.c_str(), mavstack::dds::describe_topic_qos(t).c_str());
  }
  return 0;
}

int cmd_run(const std::vector<std::string>& args) {
  std::string domain_text, profile, priority_text, observers_text, cpus_text, clock_text;
  std::vector<std::string> set_texts, lockstep_texts;
  const std::vector<std::string> files = ArgParser()
                                             .value("--clock", &clock_text)
                                             .values("--lockstep", &lockstep_texts)
                                             .value("--domain", &domain_text)
                                             .value("--profile", &profile)
                                             .value("--realtime-priority", &priority_text)
                                             .value("--observers", &observers_text)
                                             .value("--cpus", &cpus_text)
                                             .values("--set", &set_texts)
                                             .parse(args);
  int domain = -1;
  int priority = -1;
  int observers = -1;
  std::vector<int> cpus;
  std::vector<mavstack::runtime::ConfigOverride> overrides;
  try {
    if (!domain_text.empty()) domain = parse_domain(domain_text);
    if (!priority_text.empty()) priority = parse_int_in("--realtime-priority", priority_text, 0, 99);
    if (!observers_text.empty()) observers = parse_int_in("--observers", observers_text, 0, 16);
    if (!cpus_text.empty()) cpus = parse_int_list("--cpus", cpus_text, 0, CPU_SETSIZE - 1);
    for (const std::string& t : set_texts) overrides.push_back(mavstack::runtime::parse_override(t));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav run: %s\n", e.what());
    return kExitUsage;
  }
  if (files.size() != 1) return usage(stderr, kExitUsage);
  mavstack::runtime::ProcessSpec spec;
  try {
    spec = mavstack::runtime::load_process_file(files[0], mavstack::runtime::builtin_registry(), overrides);
    mavstack::runtime::check_overrides_applied(overrides, {&spec});
    mavstack::runtime::apply_clock_options(clock_text, lockstep_texts, &spec.clock);
  } catch (const mavstack::config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav run: %s\n", e.what());
    return kExitUsage;
  }
  if (domain >= 0) spec.domain_id = domain;
  if (!profile.empty()) spec.participant_profile = profile;
  if (priority >= 0) spec.realtime_priority = priority;
  if (!cpus.empty()) spec.cpus = cpus;
  if (observers >= 0) spec.observers = observers;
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
  const std::vector<std::string> files = ArgParser().parse(args);
  if (files.empty()) return usage(stderr, kExitUsage);
  for (const std::string& file : files) {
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
      return kExitUsage;
    }
  }
  return 0;
}

pid_t spawn(const std::vector<std::string>& argv) { return mavstack::tools::spawn_self(argv, false); }

int cmd_demo(const std::vector<std::string>& args) {
  std::string domain_text, profile = "mavstack_localhost";
  no_positional(ArgParser().value("--domain", &domain_text).value("--profile", &profile).parse(args));
  int domain = mavstack::dds::default_domain_id();
  try {
    if (!domain_text.empty()) domain = parse_domain(domain_text);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav demo: %s\n", e.what());
    return kExitUsage;
  }
  const std::string dir = mavstack::paths::data_file("processes") + "/";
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

int cmd_components(const std::vector<std::string>& args) {
  no_positional(ArgParser().parse(args));
  for (const auto& e : mavstack::runtime::builtin_registry().entries()) {
    std::printf("%-20s %s\n", e.type.c_str(), e.description.c_str());
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(stderr, kExitUsage);
  const std::string cmd = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (cmd == "topics") return cmd_topics(args);
    if (cmd == "run") return cmd_run(args);
    if (cmd == "check") return cmd_check(args);
    if (cmd == "demo") return cmd_demo(args);
    if (cmd == "components") return cmd_components(args);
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
  } catch (const UsageError&) {  // the commands of this file: the usage above
    return usage(stderr, kExitUsage);
  } catch (const mavstack::config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mav %s: %s\n", cmd.c_str(), e.what());
    return 1;
  }
  std::fprintf(stderr, "mav: unknown command '%s'\n", cmd.c_str());
  return usage(stderr, kExitUsage);
}
