#include "fly_command.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "mavstack/builtin/builtin.hpp"
#include "mavstack/common/eigen_arrays.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/trajectory.h"
#include "mavstack/recorder/recorder.hpp"
#include "mavstack/runtime/deployment.hpp"
#include "mavstack/runtime/lockstep.hpp"
#include "mavstack/scenario/flight_metrics.hpp"
#include "mavstack/scenario/phase_schedule.hpp"
#include "mavstack/scenario/scenario.hpp"
#include "mavstack/scenario/scenario_overrides.hpp"
#include "cli_args.hpp"
#include "fly_output.hpp"
#include "spawn_self.hpp"
#include "trajectory_conversions.hpp"
#include "trajectory_service_conversions.hpp"

namespace mavstack::tools {
namespace {
// Everything the DDS callbacks share with the phase loop.
struct Flight {
  explicit Flight(const scenario::Scenario& s) : metrics(s.phases) {}
  std::mutex m;
  std::condition_variable cv;
  std::uint64_t truth_ns{0};
  bool truth_seen{false};
  bool state_ok{false};  // the estimator has initialized: the first phase may start
  std::uint64_t state_ok_ns{0};
  std::map<std::uint64_t, msg::TrajectoryReply> replies;
  std::map<std::uint64_t, trajectory::StampedTrajectory> by_request;  // trajectories by request id
  scenario::FlightMetrics metrics;  // fed while measuring: from the first window on, until the last has passed
  bool measuring{false};
};

// The scenario's overrides (scenario::deployment_overrides on the deployment's components), checked:
// the deployment loads with them and each applies to some component.
// @throws std::invalid_argument if one applies to nothing (e.g. a seed but no plant), config::ConfigError
// if the deployment does not load with them.
std::vector<std::string> checked_overrides(const scenario::Scenario& s, bool recording) {
  const runtime::Deployment plain = runtime::load_deployment_file(s.deployment, runtime::builtin_registry());
  std::vector<scenario::DeployedComponent> components;
  for (const auto& p : plain.processes) {
    for (const auto& c : p.spec.components) components.push_back({c.name, c.type});
  }
  const std::vector<std::string> sets = scenario::deployment_overrides(s, components, recording);
  std::vector<runtime::ConfigOverride> overrides;
  for (const auto& t : sets) overrides.push_back(runtime::parse_override(t));
  const runtime::Deployment d = runtime::load_deployment_file(s.deployment, runtime::builtin_registry(), overrides);
  std::vector<const runtime::ProcessSpec*> specs;
  for (const auto& p : d.processes) specs.push_back(&p.spec);
  runtime::check_overrides_applied(overrides, specs);
  return sets;
}

int usage() {
  std::fprintf(stderr,
               "usage: mav fly SCENARIO.yaml [--deploy DEPLOY.yaml] [--domain N] [--record FILE.mcap] [--json] [--check]\n"
               "               [--lockstep '{retries: 0, ...}'] [--compression none|lz4|zstd]\n"
               "  --compression  of the recording's chunks (default zstd)\n"
               "  --check     validate the scenario, its trajectory files and its deployment with the overrides; fly nothing\n"
               "  --lockstep  the lockstep protocol's settings, laid over the scenario's and the deployment's\n");
  return kExitUsage;
}
}  // namespace

int run_fly(const std::vector<std::string>& args, const std::atomic<bool>& stop) {
  std::string deploy_override, domain_text, record_path, compression = "zstd";
  bool json = false, check_only = false;
  std::vector<std::string> files, lockstep_texts;
  try {
    files = ArgParser()
                .value("--deploy", &deploy_override)
                .value("--domain", &domain_text)
                .value("--record", &record_path)
                .flag("--json", &json)
                .flag("--check", &check_only)
                .values("--lockstep", &lockstep_texts)
                .value("--compression", &compression)
                .parse(args);
  } catch (const UsageError&) {
    return usage();
  }
  if (files.size() != 1) return usage();
  recorder::McapCompression record_compression{};
  try {
    record_compression = recorder::parse_mcap_compression(compression);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav fly: --compression: %s\n", e.what());
    return kExitUsage;
  }
  const std::string& file = files[0];
  scenario::Scenario scenario;
  try {
    scenario = scenario::load_scenario(config::ConfigNode::load_file(file));
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitUsage;
  }
  if (!deploy_override.empty()) scenario.deployment = deploy_override;
  try {
    runtime::ClockSettings check;  // bad settings are this command line's error, before anything starts
    runtime::apply_clock_options("", lockstep_texts, &check);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitUsage;
  }
  std::vector<std::string> sets;
  try {
    sets = checked_overrides(scenario, !record_path.empty());
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav fly: %s: %s\n", file.c_str(), e.what());
    return kExitUsage;
  }
  if (check_only) {
    std::printf("%s: ok (%zu phases, deployment %s, %zu overrides)\n", file.c_str(), scenario.phases.size(),
                scenario.deployment.c_str(), sets.size());
    return 0;
  }
  int domain = dds::default_domain_id();
  try {
    if (!domain_text.empty()) domain = parse_domain(domain_text);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav fly: %s\n", e.what());
    return kExitUsage;
  }

  Flight flight(scenario);
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "mav_fly";
  dds::Participant participant(o);
  dds::Writer<msg::TrajectoryRequest> requests(participant, "trajectory_request");
  dds::Writer<msg::FlightPhase> phases(participant, "flight_phase");
  dds::Reader<msg::TrajectoryReply> replies(participant, "trajectory_reply", [&](const msg::TrajectoryReply& r, const dds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(flight.m);
    flight.replies[r.request_id()] = r;
    flight.cv.notify_all();
  });
  dds::Reader<msg::Trajectory> trajectories(participant, "trajectory", [&](const msg::Trajectory& t, const dds::SampleInfo&) {
    try {
      auto core = trajectory::to_core(t);
      std::lock_guard<std::mutex> lock(flight.m);
      flight.by_request[core.request_id] = core;
      flight.cv.notify_all();
    } catch (const std::invalid_argument&) {
    }
  });
  // Created once everything else is matched: the plant's clock waits for this reader (and the recorder's).
  const auto make_truth_reader = [&] {
    return std::make_unique<dds::Reader<msg::GroundTruth>>(participant, "ground_truth", [&](const msg::GroundTruth& g, const dds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(flight.m);
    const std::uint64_t stamp = g.header().stamp_ns();
    if (flight.measuring) flight.metrics.add_truth(stamp, to_eigen(g.p_W()));
    flight.truth_ns = std::max(flight.truth_ns, stamp);
    flight.truth_seen = true;
    flight.cv.notify_all();
  });
  };

  // Only the first ok state is needed: the reader is deleted once it came (one 1 kHz reader fewer for the
  // estimator to serve during the flight).
  auto states = std::make_unique<dds::Reader<msg::VehicleState>>(participant, "vehicle_state", [&](const msg::VehicleState& v, const dds::SampleInfo&) {
    if ((v.status_flags() & msg::STATE_OK) == 0u) return;
    std::lock_guard<std::mutex> lock(flight.m);
    if (!flight.state_ok) {
      flight.state_ok = true;
      flight.state_ok_ns = v.header().stamp_ns();
      flight.cv.notify_all();
    }
  });

  // The recorder (Cyclone DDS, an independent implementation) starts before the deployment so that it
  // sees every writer from its first sample on.
  std::unique_ptr<recorder::Recorder> rec;
  if (!record_path.empty()) {
    recorder::RecorderOptions ro;
    ro.domain_id = domain;
    ro.mcap.compression = record_compression;
    rec = std::make_unique<recorder::Recorder>(record_path, ro);
    rec->start();
  }

  std::vector<std::string> launch_argv{"mav", "launch", scenario.deployment, "--domain", std::to_string(domain)};
  if (rec) {  // every process's writers reach the recorder from their first sample on, this runner's too
    launch_argv.push_back("--observers");
    launch_argv.push_back("1");
  }
  for (const auto& t : sets) {
    launch_argv.push_back("--set");
    launch_argv.push_back(t);
  }
  // The scenario's clock, then the command line's lockstep settings: every process of the deployment.
  const std::vector<std::string> clock = scenario::clock_arguments(scenario);
  launch_argv.insert(launch_argv.end(), clock.begin(), clock.end());
  for (const auto& t : lockstep_texts) launch_argv.insert(launch_argv.end(), {"--lockstep", t});
  const pid_t launcher = spawn_self(launch_argv, true);
  const auto wall_end = std::chrono::steady_clock::now() + std::chrono::duration<double>(scenario.timeout_s);
  const auto wait_for = [&](std::unique_lock<std::mutex>& lock, auto predicate, double wall_s) {
    const auto until = std::min(wall_end, std::chrono::steady_clock::now() + std::chrono::duration<double>(wall_s));
    while (!predicate()) {
      if (stop.load() || std::chrono::steady_clock::now() >= until) return false;
      int st = 0;
      if (waitpid(launcher, &st, WNOHANG) == launcher) return false;  // the deployment ended under us
      flight.cv.wait_for(lock, std::chrono::milliseconds(50));
    }
    return true;
  };

  std::string failure;
  requests.wait_for_matched(1, 20.0);
  if (rec && !rec->wait_for_writers({"trajectory_request", "trajectory_reply", "flight_phase", "trajectory", "imu",
                                     "pose", "ground_truth", "vehicle_state", "controller_reference",
                                     "rate_thrust_command", "angular_accel_thrust", "rotor_command"},
                                    20.0)) {
    std::fprintf(stderr, "[warn] [fly] the recorder has not matched every writer yet; the recording may miss samples\n");
  }
  if (rec && !participant.wait_for_foreign_readers(1, 20.0).empty()) {
    std::fprintf(stderr, "[warn] [fly] this runner's writers have not matched the recorder yet; it may miss requests\n");
  }
  const auto truth = make_truth_reader();
  {
    std::unique_lock<std::mutex> lock(flight.m);
    if (!wait_for(lock, [&] { return flight.truth_seen; }, 60.0)) failure = "no ground truth from the deployment";
    if (failure.empty() && !wait_for(lock, [&] { return flight.state_ok; }, 60.0)) {
      failure = "the vehicle state never became ok (estimator not initialized)";
    }
  }
  states.reset();
  // Phase boundaries are fixed in simulated time (scenario::PhaseSchedule): each request is stamped with its
  // phase's start and sent once the previous trajectory has finished moving.
  std::uint64_t first_start = 0;
  {
    std::lock_guard<std::mutex> lock(flight.m);
    const scenario::FirstPhaseStart first = scenario::first_phase_start(flight.state_ok_ns, flight.truth_ns);
    if (first.late) {  // the waits above took longer (real time, slow start)
      std::fprintf(stderr, "[warn] [fly] first phase starts late (t = %.3f s): not deterministic\n",
                   static_cast<double>(flight.truth_ns) * 1e-9);
    }
    first_start = first.start_ns;
    flight.measuring = true;
  }
  scenario::PhaseSchedule schedule(scenario.phases, first_start);
  while (!schedule.done() && failure.empty()) {
    const scenario::Phase& phase = schedule.next();
    std::unique_lock<std::mutex> lock(flight.m);
    const scenario::PhaseWindow* window = nullptr;
    if (phase.request) {
      if (!wait_for(lock, [&] { return flight.truth_ns >= schedule.motion_end_ns(); }, scenario.timeout_s)) {
        failure = "phase '" + phase.name + "': the previous trajectory did not finish";
        break;
      }
      const std::uint64_t start = schedule.next_start_ns();
      if (flight.truth_ns >= start) {
        std::fprintf(stderr, "[warn] [fly] phase '%s' requested late (t = %.3f s > start %.3f s): not deterministic\n",
                     phase.name.c_str(), static_cast<double>(flight.truth_ns) * 1e-9, static_cast<double>(start) * 1e-9);
      }
      const std::uint64_t id = schedule.next_request_id();
      msg::TrajectoryRequest r = trajectory::to_msg(*phase.request, id, false, start);
      lock.unlock();
      requests.publish(r);
      lock.lock();
      if (!wait_for(lock, [&] { return flight.replies.count(id) != 0 && flight.by_request.count(id) + !flight.replies[id].accepted() > 0; }, 30.0)) {
        failure = "phase '" + phase.name + "': no reply to its trajectory request";
        break;
      }
      const msg::TrajectoryReply reply = flight.replies[id];
      if (!reply.accepted()) {
        failure = "phase '" + phase.name + "': request rejected: " + reply.reason().to_string();
        break;
      }
      const trajectory::StampedTrajectory& t = flight.by_request[id];
      flight.metrics.add_trajectory(t.polynomial, t.start_time_ns);
      window = &schedule.fly(t.start_time_ns, t.polynomial.duration());
    } else {
      window = &schedule.hold();
    }
    flight.metrics.add_window(*window);
    msg::FlightPhase fp;
    fp.header().stamp_ns(window->start_ns);
    fp.header().sample_stamp_ns(window->start_ns);
    fp.scenario(scenario.name);
    fp.index(static_cast<std::uint16_t>(window->index));
    fp.name(window->name);
    fp.start_ns(window->start_ns);
    fp.end_ns(window->end_ns);
    fp.request_id(window->request_id);
    lock.unlock();
    phases.publish(fp);
  }
  std::vector<scenario::PhaseMetrics> metrics;
  {
    // The last phase's window must have passed before the deployment stops.
    std::unique_lock<std::mutex> lock(flight.m);
    if (failure.empty() && !wait_for(lock, [&] { return flight.truth_ns >= schedule.next_start_ns(); }, scenario.timeout_s)) {
      failure = "the flight did not complete (timeout, signal or deployment ended)";
    }
    flight.measuring = false;
    metrics = flight.metrics.phases();
  }
  if (!json) std::fputs(fly_log_lines(metrics).c_str(), stderr);
  if (rec) {
    // The recorder reads over UDP and can trail this runner's own reader: let it catch up with the end of
    // the last window (ground truth at its nominal rate from t = 0), plus 50 ms for the other topics'
    // samples of the last steps, so that every phase is whole in the recording (mav report's RMS).
    const double truth_hz = dds::TopicCatalog::builtin().get("ground_truth").rate_hz;
    const auto want = static_cast<std::uint64_t>((static_cast<double>(schedule.next_start_ns()) * 1e-9 + 0.05) * truth_hz);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    const auto truth_recorded = [&] {
      for (const auto& c : rec->counts()) {
        if (c.topic == "ground_truth") return c.messages;
      }
      return std::uint64_t{0};
    };
    while (truth_recorded() < want && std::chrono::steady_clock::now() < until && kill(launcher, 0) == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    rec->stop();
    std::uint64_t total = 0;
    for (const auto& c : rec->counts()) total += c.messages;
    std::fprintf(stderr, "[info] [fly] recorded %llu messages on %zu topics to %s (%llu bytes, %s; recorder thread CPU %.3f s)\n",
                 static_cast<unsigned long long>(total), rec->counts().size(), record_path.c_str(),
                 static_cast<unsigned long long>(rec->file_size()), recorder::compression_name(record_compression),
                 rec->record_thread_cpu_s());
  }
  kill(launcher, SIGTERM);
  int status = 0;
  waitpid(launcher, &status, 0);
  {
    // The deployment's processes were all waited for (by the launcher, and it by us): their CPU is here.
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    const double cpu_s = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
    std::lock_guard<std::mutex> lock(flight.m);
    const double sim_s = static_cast<double>(flight.truth_ns) * 1e-9;
    std::fprintf(stderr, "[info] [fly] stack CPU %.2f s for %.2f s simulated: %.1f ms per simulated second\n", cpu_s,
                 sim_s, sim_s > 0.0 ? cpu_s / sim_s * 1e3 : 0.0);
  }

  std::fputs(json ? fly_json(scenario.name, failure.empty(), metrics).c_str() : fly_table(metrics).c_str(), stdout);
  if (!failure.empty()) {
    std::fprintf(stderr, "mav fly: %s\n", failure.c_str());
    return 1;
  }
  return 0;
}
}  // namespace mavstack::tools
