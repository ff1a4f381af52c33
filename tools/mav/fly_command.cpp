#include "fly_command.hpp"

#include "spawn_self.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "mavstack/common/clock.hpp"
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
#include "mavstack/sim/sim_config.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"
#include "mavstack/trajectory/trajectory_request_config.hpp"
#include "trajectory_conversions.hpp"
#include "trajectory_service_conversions.hpp"

namespace mavstack::tools {
namespace {
constexpr int kExitConfig = 2;

struct Phase {
  std::string name;
  std::optional<trajectory::TrajectoryRequest> request;  // trajectory phase
  double duration_s{0.0};                                // hover: hold time; trajectory: settle time after it
};

struct Scenario {
  std::string name;
  std::string deployment;
  double timeout_s{900.0};
  std::vector<Phase> phases;
  // Overrides of the deployment's configs; empty: as the deployment has them.
  std::string vehicle;                   // every component's `vehicle` (absolute path)
  std::optional<std::uint64_t> seed;     // the plant's noise seed
  std::string mode;                      // the deployment's clock: lockstep or realtime
  std::string lockstep;                  // the lockstep protocol's settings laid over the deployment's (flow map)
  std::optional<std::string> sim_yaml;   // laid over the plant's sim config (sensors, wind, faults)
  std::vector<std::string> sets;         // raw COMPONENT.KEY=VALUE overrides
};

Scenario load_scenario(const config::ConfigNode& root) {
  root.reject_unknown_keys({"scenario", "phases"});
  const config::ConfigNode head = root.child("scenario");
  head.reject_unknown_keys({"name", "deployment", "timeout_s", "vehicle", "seed", "mode", "lockstep", "sim", "set"});
  Scenario s;
  s.name = head.read_required<std::string>("name");
  head.check(!s.name.empty() && s.name.size() <= 64, "name", "must be 1 to 64 characters (FlightPhase.scenario)");
  s.deployment = head.resolve_path(head.read_required<std::string>("deployment"));
  head.read_optional("timeout_s", &s.timeout_s);
  head.check(s.timeout_s > 0.0, "timeout_s", "must be > 0");
  if (head.has("vehicle")) {
    s.vehicle = std::filesystem::absolute(head.resolve_path(head.read_required<std::string>("vehicle"))).string();
    vehicle::load_vehicle_file(s.vehicle);  // a bad vehicle is this file's error, before anything starts
  }
  if (head.has("seed")) s.seed = head.read_required<std::uint64_t>("seed");
  if (head.has("mode")) {
    s.mode = head.read_required<std::string>("mode");
    head.check(s.mode == "lockstep" || s.mode == "realtime", "mode", "expected lockstep or realtime, got '" + s.mode + "'");
  }
  if (head.has("lockstep")) {
    runtime::LockstepSettings check;  // validated here, so that its errors name this file and line
    runtime::read_lockstep_settings(head.child("lockstep"), &check);
    s.lockstep = head.child("lockstep").to_flow_yaml();
  }
  if (head.has("sim")) {
    // Validated here, over the defaults, so that its errors name this file and line.
    sim::load_sim_config(head.child("sim"));
    s.sim_yaml = head.child("sim").to_flow_yaml();
  }
  if (head.has("set")) s.sets = head.read_required<std::vector<std::string>>("set");
  const config::ConfigNode list = root.child("phases");
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a non-empty list of phases");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const config::ConfigNode p = list.at(i);
    p.reject_unknown_keys({"name", "trajectory", "hover_s", "settle_s"});
    Phase ph;
    ph.name = p.read_required<std::string>("name");
    p.check(!ph.name.empty() && ph.name.size() <= 64, "name", "must be 1 to 64 characters (FlightPhase.name)");
    p.check(p.has("trajectory") != p.has("hover_s"), "trajectory", "a phase has either trajectory or hover_s");
    if (p.has("trajectory")) {
      ph.request = trajectory::load_trajectory_request(
          config::ConfigNode::load_file(p.resolve_path(p.read_required<std::string>("trajectory"))));
      p.read_optional("settle_s", &ph.duration_s);
      p.check(ph.duration_s >= 0.0, "settle_s", "must be >= 0");
    } else {
      ph.duration_s = p.read_required<double>("hover_s");
      p.check(ph.duration_s > 0.0, "hover_s", "must be > 0");
    }
    s.phases.push_back(std::move(ph));
  }
  return s;
}

struct PhaseStats {
  std::string name;
  std::uint64_t samples{0};
  Eigen::Vector3d sum_sq{Eigen::Vector3d::Zero()};
  double max_m{0.0};
  Eigen::Vector3d max_axis_m{Eigen::Vector3d::Zero()};
  std::uint64_t first_ns{0}, last_ns{0};
  void add(std::uint64_t stamp, const Eigen::Vector3d& e) {
    if (samples++ == 0) first_ns = stamp;
    last_ns = stamp;
    sum_sq += e.cwiseAbs2();
    max_m = std::max(max_m, e.norm());
    max_axis_m = max_axis_m.cwiseMax(e.cwiseAbs());
  }
  double rms_m() const { return samples ? std::sqrt(sum_sq.sum() / static_cast<double>(samples)) : 0.0; }
  Eigen::Vector3d rms_axis_m() const {
    return samples ? Eigen::Vector3d((sum_sq / static_cast<double>(samples)).cwiseSqrt()) : Eigen::Vector3d::Zero();
  }
  double duration_s() const { return static_cast<double>(last_ns - first_ns) * 1e-9; }
};

// Everything the DDS callbacks share with the phase loop.
struct Flight {
  std::mutex m;
  std::condition_variable cv;
  std::uint64_t truth_ns{0};
  bool truth_seen{false};
  bool state_ok{false};  // the estimator has initialized: the first phase may start
  std::uint64_t state_ok_ns{0};
  std::map<std::uint64_t, msg::TrajectoryReply> replies;
  std::map<std::uint64_t, trajectory::StampedTrajectory> by_request;  // trajectories by request id
  std::vector<trajectory::StampedTrajectory> flown;  // accepted, in start order
  // Phase windows [start, end) in simulated time; a ground-truth sample counts for the phase it falls in.
  std::vector<PhaseStats>* stats{nullptr};
  std::vector<std::uint64_t> window_start, window_end;
};

// The reference as the controller flies it: the latest trajectory that has started, held at its end;
// before the first one, the vehicle where it is (no error counted there anyway).
Eigen::Vector3d reference_at(const Flight& f, std::uint64_t stamp, const Eigen::Vector3d& truth) {
  for (auto it = f.flown.rbegin(); it != f.flown.rend(); ++it) {
    if (stamp >= it->start_time_ns) return it->polynomial.sample(static_cast<double>(stamp - it->start_time_ns) * 1e-9).p_W;
  }
  return truth;
}

// The scenario's overrides as --set texts for `mav launch`, found by component type in the deployment.
// @throws std::invalid_argument if one applies to nothing (e.g. a seed but no plant), config::ConfigError
// if the deployment does not load with them.
std::vector<std::string> deployment_overrides(const Scenario& s, bool recording) {
  const runtime::Deployment plain = runtime::load_deployment_file(s.deployment, runtime::builtin_registry());
  std::vector<std::string> sets;
  bool plant = false;
  for (const auto& p : plain.processes) {
    for (const auto& c : p.spec.components) {
      if (c.type == "plant") {
        plant = true;
        // The clock starts once this runner reads ground truth, and the recorder, if any, reads every
        // topic the plant waits for: nothing is missed, and the recorder does not count as a stack reader.
        sets.push_back(c.name + ".wait_for_truth_readers=1");
        if (recording) sets.push_back(c.name + ".extra_readers=1");
        if (s.seed) sets.push_back(c.name + ".sim.seed=" + std::to_string(*s.seed));
        if (s.sim_yaml) sets.push_back(c.name + ".sim=" + *s.sim_yaml);
      }
    }
  }
  if (!plant && (s.seed || s.sim_yaml)) {
    throw std::invalid_argument("scenario sets seed or sim, but " + s.deployment + " has no plant");
  }
  if (!s.vehicle.empty()) sets.push_back("*.vehicle=" + s.vehicle);
  sets.insert(sets.end(), s.sets.begin(), s.sets.end());
  std::vector<runtime::ConfigOverride> overrides;
  for (const auto& t : sets) overrides.push_back(runtime::parse_override(t));
  const runtime::Deployment d = runtime::load_deployment_file(s.deployment, runtime::builtin_registry(), overrides);
  std::vector<const runtime::ProcessSpec*> specs;
  for (const auto& p : d.processes) specs.push_back(&p.spec);
  runtime::check_overrides_applied(overrides, specs);
  return sets;
}
}  // namespace

int run_fly(const std::vector<std::string>& in, const std::atomic<bool>& stop) {
  std::vector<std::string> args = in;
  std::string deploy_override, domain_text, record_path, lockstep_override, compression = "zstd";
  bool json = false, check_only = false;
  for (std::size_t i = 0; i < args.size();) {
    if ((args[i] == "--deploy" || args[i] == "--domain" || args[i] == "--record" || args[i] == "--lockstep" ||
         args[i] == "--compression") &&
        i + 1 < args.size()) {
      (args[i] == "--deploy"        ? deploy_override
       : args[i] == "--domain"      ? domain_text
       : args[i] == "--record"      ? record_path
       : args[i] == "--compression" ? compression
                                    : lockstep_override) = args[i + 1];
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
    } else if (args[i] == "--json" || args[i] == "--check") {
      (args[i] == "--json" ? json : check_only) = true;
      args.erase(args.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
  if (args.size() != 1) {
    std::fprintf(stderr,
                 "usage: mav fly SCENARIO.yaml [--deploy DEPLOY.yaml] [--domain N] [--record FILE.mcap] [--json] [--check]\n"
                 "               [--lockstep '{retries: 0, ...}'] [--compression none|lz4|zstd]\n"
                 "  --compression  of the recording's chunks (default zstd)\n"
                 "  --lockstep  the lockstep protocol's settings, laid over the scenario's and the deployment's\n"
                 "  --check  validate the scenario, its trajectory files and its deployment with the overrides; fly nothing\n");
    return kExitConfig;
  }
  recorder::McapCompression record_compression{};
  try {
    record_compression = recorder::parse_mcap_compression(compression);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav fly: --compression: %s\n", e.what());
    return kExitConfig;
  }
  Scenario scenario;
  try {
    scenario = load_scenario(config::ConfigNode::load_file(args[0]));
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfig;
  }
  if (!deploy_override.empty()) scenario.deployment = deploy_override;
  if (!lockstep_override.empty()) {
    try {
      runtime::LockstepSettings check;
      runtime::read_lockstep_settings(config::ConfigNode::load_string(lockstep_override, "--lockstep"), &check);
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return kExitConfig;
    }
  }
  std::vector<std::string> sets;
  try {
    sets = deployment_overrides(scenario, !record_path.empty());
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitConfig;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "mav fly: %s: %s\n", args[0].c_str(), e.what());
    return kExitConfig;
  }
  if (check_only) {
    std::printf("%s: ok (%zu phases, deployment %s, %zu overrides)\n", args[0].c_str(), scenario.phases.size(),
                scenario.deployment.c_str(), sets.size());
    return 0;
  }
  const int domain = domain_text.empty() ? dds::default_domain_id() : std::stoi(domain_text);

  Flight flight;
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
    const Eigen::Vector3d p = to_eigen(g.p_W());
    for (std::size_t i = 0; flight.stats != nullptr && i < flight.window_start.size(); ++i) {
      if (stamp >= flight.window_start[i] && stamp < flight.window_end[i]) {
        (*flight.stats)[i].add(stamp, p - reference_at(flight, stamp, p));
        break;
      }
    }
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
  // The scenario's clock, for every process of the deployment (each component reads it from its context).
  if (!scenario.mode.empty()) launch_argv.insert(launch_argv.end(), {"--clock", scenario.mode});
  if (!scenario.lockstep.empty()) launch_argv.insert(launch_argv.end(), {"--lockstep", scenario.lockstep});
  if (!lockstep_override.empty()) launch_argv.insert(launch_argv.end(), {"--lockstep", lockstep_override});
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

  std::vector<PhaseStats> stats(scenario.phases.size());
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
  // Phase boundaries are fixed in simulated time, so that a lockstep flight does not depend on how fast
  // this process reacts: each request is stamped with its phase's start (the service starts the trajectory
  // there) and sent once the previous trajectory has finished moving, i.e. during the previous phase's
  // settle or hover time, before its start.
  // The first phase starts on the first whole second at least kLeadS after the estimator's first ok state
  // (whole: this runner's best-effort reader may miss the first ok states), a point in simulated time that
  // makes two lockstep flights of one scenario the same flight, whatever the deployment.
  constexpr std::uint64_t kLeadS = 2;
  std::uint64_t next_start = 0;
  std::uint64_t motion_end = 0;   // end of the last trajectory's motion
  {
    std::lock_guard<std::mutex> lock(flight.m);
    next_start = (flight.state_ok_ns / 1'000'000'000ull + kLeadS + 1) * 1'000'000'000ull;
    if (flight.truth_ns + 100'000'000ull >= next_start) {  // the waits above took longer (real time, slow start)
      std::fprintf(stderr, "[warn] [fly] first phase starts late (t = %.3f s): not deterministic\n",
                   static_cast<double>(flight.truth_ns) * 1e-9);
      next_start = flight.truth_ns + 500'000'000ull;
    }
    flight.stats = &stats;
    for (std::size_t i = 0; i < scenario.phases.size(); ++i) stats[i].name = scenario.phases[i].name;
  }
  for (std::size_t i = 0; i < scenario.phases.size() && failure.empty(); ++i) {
    const Phase& phase = scenario.phases[i];
    std::unique_lock<std::mutex> lock(flight.m);
    const std::uint64_t start = next_start;
    std::uint64_t end = 0;
    if (phase.request) {
      if (!wait_for(lock, [&] { return flight.truth_ns >= motion_end; }, scenario.timeout_s)) {
        failure = "phase '" + phase.name + "': the previous trajectory did not finish";
        break;
      }
      if (flight.truth_ns >= start) {
        std::fprintf(stderr, "[warn] [fly] phase '%s' requested late (t = %.3f s > start %.3f s): not deterministic\n",
                     phase.name.c_str(), static_cast<double>(flight.truth_ns) * 1e-9, static_cast<double>(start) * 1e-9);
      }
      const std::uint64_t id = i + 1;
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
      flight.flown.push_back(t);
      motion_end = t.start_time_ns + static_cast<std::uint64_t>(t.polynomial.duration() * 1e9);
      end = motion_end + static_cast<std::uint64_t>(phase.duration_s * 1e9);
      flight.window_start.push_back(t.start_time_ns);
    } else {
      end = start + static_cast<std::uint64_t>(phase.duration_s * 1e9);
      flight.window_start.push_back(start);
    }
    flight.window_end.push_back(end);
    next_start = end;
    msg::FlightPhase fp;
    fp.header().stamp_ns(flight.window_start.back());
    fp.header().sample_stamp_ns(flight.window_start.back());
    fp.scenario(scenario.name);
    fp.index(static_cast<std::uint16_t>(i));
    fp.name(phase.name);
    fp.start_ns(flight.window_start.back());
    fp.end_ns(end);
    fp.request_id(phase.request ? i + 1 : 0);
    lock.unlock();
    phases.publish(fp);
  }
  {
    // The last phase's window must have passed before the deployment stops.
    std::unique_lock<std::mutex> lock(flight.m);
    if (failure.empty() && !wait_for(lock, [&] { return flight.truth_ns >= next_start; }, scenario.timeout_s)) {
      failure = "the flight did not complete (timeout, signal or deployment ended)";
    }
    flight.stats = nullptr;
  }
  if (!json) {
    for (const PhaseStats& st : stats) {
      std::fprintf(stderr, "[info] [fly] %-10s rms %.4f m  max %.4f m  (x %.4f, y %.4f, z %.4f)  %.2f s\n", st.name.c_str(),
                   st.rms_m(), st.max_m, st.rms_axis_m().x(), st.rms_axis_m().y(), st.rms_axis_m().z(), st.duration_s());
    }
  }
  if (rec) {
    // The recorder reads over UDP and can trail this runner's own reader: let it catch up with the end of
    // the last window (ground truth at its nominal rate from t = 0), plus 50 ms for the other topics'
    // samples of the last steps, so that every phase is whole in the recording (mav report's RMS).
    const double truth_hz = dds::TopicCatalog::builtin().get("ground_truth").rate_hz;
    const auto want = static_cast<std::uint64_t>((static_cast<double>(next_start) * 1e-9 + 0.05) * truth_hz);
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

  if (json) {
    std::printf("{\"scenario\": \"%s\", \"completed\": %s, \"phases\": [", scenario.name.c_str(), failure.empty() ? "true" : "false");
    for (std::size_t i = 0; i < stats.size(); ++i) {
      const PhaseStats& s = stats[i];
      const Eigen::Vector3d a = s.rms_axis_m();
      const Eigen::Vector3d& mx = s.max_axis_m;
      std::printf("%s{\"name\": \"%s\", \"rms_m\": %.9g, \"max_m\": %.9g, \"rms_axis_m\": [%.9g, %.9g, %.9g], "
                  "\"max_axis_m\": [%.9g, %.9g, %.9g], \"duration_s\": %.6g, \"samples\": %llu}",
                  i ? ", " : "", s.name.c_str(), s.rms_m(), s.max_m, a.x(), a.y(), a.z(), mx.x(), mx.y(), mx.z(),
                  s.duration_s(), static_cast<unsigned long long>(s.samples));
    }
    std::printf("]}\n");
  } else {
    std::printf("%-10s %10s %10s %10s %10s %10s %9s\n", "phase", "rms (m)", "max (m)", "rms x", "rms y", "rms z", "time (s)");
    for (const PhaseStats& s : stats) {
      const Eigen::Vector3d a = s.rms_axis_m();
      std::printf("%-10s %10.4f %10.4f %10.4f %10.4f %10.4f %9.2f\n", s.name.c_str(), s.rms_m(), s.max_m, a.x(), a.y(), a.z(),
                  s.duration_s());
    }
  }
  if (!failure.empty()) {
    std::fprintf(stderr, "mav fly: %s\n", failure.c_str());
    return 1;
  }
  return 0;
}
}  // namespace mavstack::tools
