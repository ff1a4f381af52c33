#include "plant_node.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/clock.hpp"
#include "mavstack/common/latency_stats.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/common/sample_gate.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/runtime/lockstep.hpp"
#include "mavstack/sim/plant.hpp"
#include "plant_conversions.hpp"

namespace mavstack::sim {
PlantNodeConfig load_plant_node_config(const config::ConfigNode& node) {
  node.reject_unknown_keys({"vehicle", "sim", "sim_file", "duration_s", "wait_for_readers", "wait_for_pose_readers", "wait_for_truth_readers",
                            "extra_readers", "discovery_timeout_s"});
  PlantNodeConfig c;
  c.vehicle_file = node.resolve_path(node.read_required<std::string>("vehicle"));
  c.setup = allocation::load_allocation_file(c.vehicle_file, &allocation::process_geometry_registry());
  // sim_file is the base, sim's keys override it (scenarios and --set change a seed, the wind, a fault).
  const config::ConfigNode inline_sim =
      node.has("sim") ? node.child("sim") : config::ConfigNode::load_string("{}", node.file());
  if (node.has("sim_file")) {
    const config::ConfigNode file =
        config::ConfigNode::load_file(node.resolve_path(node.read_required<std::string>("sim_file")));
    c.sim = load_sim_config(config::ConfigNode::merged(file, inline_sim));
  } else {
    c.sim = load_sim_config(inline_sim);
  }
  node.read_optional("duration_s", &c.duration_s);
  node.read_optional("wait_for_readers", &c.wait_for_readers);
  node.read_optional("wait_for_pose_readers", &c.wait_for_pose_readers);
  node.read_optional("wait_for_truth_readers", &c.wait_for_truth_readers);
  node.read_optional("extra_readers", &c.extra_readers);
  node.read_optional("discovery_timeout_s", &c.discovery_timeout_s);
  node.check(c.duration_s >= 0.0, "duration_s", "must be >= 0 (0: until stopped)");
  node.check(c.wait_for_readers >= 0, "wait_for_readers", "must be >= 0");
  node.check(c.wait_for_pose_readers >= 0, "wait_for_pose_readers", "must be >= 0");
  node.check(c.wait_for_truth_readers >= 0, "wait_for_truth_readers", "must be >= 0");
  node.check(c.extra_readers >= 0, "extra_readers", "must be >= 0");
  node.check(c.discovery_timeout_s > 0.0, "discovery_timeout_s", "must be > 0");
  try {
    // Built here so that a vehicle the physics cannot take (e.g. the lumped form) fails at load.
    Plant probe(make_plant_model(c.setup.vehicle, rotors_from_geometry(*c.setup.geometry, c.setup.vehicle)), c.sim);
  } catch (const std::invalid_argument& e) {
    node.fail(std::string("vehicle ") + c.vehicle_file + " cannot be simulated: " + e.what());
  }
  return c;
}

namespace {
class PlantNode : public runtime::Component {
 public:
  PlantNode(const runtime::ComponentContext& ctx, const PlantNodeConfig& config)
      : name_(ctx.instance_name),
        config_(config),
        clock_(ctx.clock),
        plant_(make_plant_model(config.setup.vehicle, rotors_from_geometry(*config.setup.geometry, config.setup.vehicle)),
               config.sim),
        step_ns_(static_cast<std::uint64_t>(config.sim.step_s * 1e9 + 0.5)),
        imu_writer_(ctx.participant, "imu"),
        pose_writer_(ctx.participant, "pose"),
        speeds_writer_(ctx.participant, "rotor_speeds"),
        truth_writer_(ctx.participant, "ground_truth"),
        command_reader_(ctx.participant, "rotor_command",
                        [this](const msg::RotorCommand& c, const dds::SampleInfo& i) { on_command(c, i); }) {
    command_.armed = false;
    command_.speed_rad_s = RotorVector::Zero(plant_.rotor_count());
  }
  ~PlantNode() override { stop(); }

  void start() override {
    thread_ = std::thread([this] { run(); });
  }
  void stop() override {
    running_ = false;
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"steps", steps_.load()},
                  {"sim_time_ms", sim_time_ns_.load() / 1000000},
                  {"lockstep_timeouts", timeouts_.load()},
                  {"lockstep_resends", resends_.load()},
                  {"lockstep_final_calls", final_calls_.load()},
                  {"lockstep_last_calls", last_calls_.load()},
                  {"overruns", overruns_.load()},
                  {"max_stall_us", max_stall_ns_.load() / 1000},
                  {"bad_commands", bad_commands_.load()},
                  {"faults", faults_.load()}};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      h.counters.push_back({"loop_latency_count", loop_latency_.count()});
      h.counters.push_back({"loop_latency_p50_ns", loop_latency_.percentile_ns(0.50)});
      h.counters.push_back({"loop_latency_p99_ns", loop_latency_.percentile_ns(0.99)});
      h.counters.push_back({"loop_latency_max_ns", loop_latency_.max_ns()});
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      append_gate_counters("rotor_command", command_gate_.counters(), &h.counters);
    }
    if (timeouts_.load() > 0) {
      h.level = 1;
      h.message = std::to_string(timeouts_.load()) + " lockstep timeouts";
    }
    h.finished = finished_.load();
    return h;
  }

 private:
  void on_command(const msg::RotorCommand& m, const dds::SampleInfo& info) {
    const auto c = to_core(m, plant_.rotor_count());
    if (!c) {
      ++bad_commands_;
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::uint64_t stamp = m.header().stamp_ns();
      const bool sane = c->speed_rad_s.allFinite();
      // A command answers an IMU sample this plant sent: one stamped later than the newest is from the future
      // (and in lockstep it would answer every step to come).
      const SampleVerdict v = imu_sent_stamp_ns_ != UINT64_MAX && stamp > imu_sent_stamp_ns_
                                  ? command_gate_.reject(SampleVerdict::kFuture)
                                  : command_gate_.check(stamp, m.header().seq(), sane,
                                                        clock_.mode == runtime::ClockMode::kLockstep);
      if (!accepted(v) && v != SampleVerdict::kRepeat) return;  // the last accepted command stays
      // The closed loop's latency: the IMU sample leaving the plant to the command computed from it
      // arriving here, both on the DDS clock (the command's reception time; its publish time in-process).
      if (m.header().sample_stamp_ns() == imu_sent_stamp_ns_ && !imu_answered_) {
        imu_answered_ = true;
        if (info.reception_timestamp_ns >= imu_sent_ns_) loop_latency_.add(info.reception_timestamp_ns - imu_sent_ns_);
      }
      command_ = *c;
      command_stamp_ns_ = m.header().stamp_ns();
      have_command_ = true;
    }
    cv_.notify_all();
  }

  void publish(const StepOutputs& out) {
    for (const PoseMeasurement& s : out.pose) {
      msg::PoseMeasurement m = to_msg(s, config_.sim.pose);
      pose_writer_.publish(m);
    }
    for (const RotorSpeedMeasurement& s : out.rotor_speeds) {
      msg::RotorSpeeds m = to_msg(s, plant_.model().rotor_speed_unit_rad_s);
      speeds_writer_.publish(m);
    }
    for (const GroundTruth& s : out.ground_truth) {
      msg::GroundTruth m = to_msg(s, plant_.rotor_count());
      truth_writer_.publish(m);
    }
    // The IMU sample last: it starts the control chain, which on a shared CPU would otherwise wait for the
    // simulator's own outputs (ground truth, rotor speeds: no real vehicle publishes them).
    for (const ImuSample& s : out.imu) {
      last_imu_ = to_msg(s);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        imu_sent_stamp_ns_ = last_imu_.header().stamp_ns();
        imu_sent_ns_ = dds::dds_clock_now_ns();
        imu_answered_ = false;
      }
      imu_writer_.publish(last_imu_);
    }
    for (const FaultEvent& f : out.faults) {
      ++faults_;
      static constexpr const char* kKinds[] = {"rotor_loss", "motor_stop", "pose_dropout begins", "pose_dropout ends",
                                               "imu_spike"};
      log::warn(name_, "fault at t = " + std::to_string(static_cast<double>(f.stamp_ns) * 1e-9) + " s: " +
                           kKinds[static_cast<int>(f.kind)] +
                           (f.rotor_index >= 0 ? ", rotor " + std::to_string(f.rotor_index + 1) : std::string()));
    }
  }

  // The command answering the IMU sample stamped `stamp`, asked for again as the lockstep protocol says
  // (runtime/lockstep.hpp); nullopt if none came before giving up (or on stop).
  std::optional<RotorCommand> await_answer(std::uint64_t stamp) {
    const runtime::LockstepRequester requester(clock_.lockstep);
    const auto timeout = std::chrono::duration<double>(clock_.lockstep.timeout_s);
    const std::uint64_t first_sent_ns = clock::now_ns();
    bool final_counted = false, last_counted = false;
    for (int resends = 0; running_;) {
      std::unique_lock<std::mutex> lock(mutex_);
      if (cv_.wait_for(lock, timeout, [&] { return !running_ || (have_command_ && command_stamp_ns_ >= stamp); })) {
        if (!running_) return std::nullopt;
        return command_;
      }
      lock.unlock();
      const auto next = requester.next(resends, static_cast<double>(clock::now_ns() - first_sent_ns) * 1e-9);
      if (!next) return std::nullopt;
      ++resends;
      ++resends_;
      if (next->call == runtime::LockstepCall::kFinal && !final_counted) final_counted = (++final_calls_, true);
      if (next->call == runtime::LockstepCall::kLast && !last_counted) last_counted = (++last_calls_, true);
      // The same sample again (same stamp and number): the answer or one of its inputs was lost or is late.
      last_imu_.lockstep_attempt(next->attempt);
      last_imu_.lockstep_call(static_cast<std::uint8_t>(next->call));
      imu_writer_.write(last_imu_);
    }
    return std::nullopt;
  }

  void run() {
    // A reader outside the deployment (the recorder) matches too and must not stand in for one of the
    // stack's: a clock started early costs the estimator its first samples, and the flight differs.
    const auto wait_for_readers = [&](const auto& writer, int stack_count, const char* topic) {
      const int count = stack_count > 0 ? stack_count + config_.extra_readers : 0;
      if (count > 0 && !writer.wait_for_matched(count, config_.discovery_timeout_s)) {
        log::warn(name_, "fewer than " + std::to_string(count) + " " + topic + " readers after " +
                             std::to_string(config_.discovery_timeout_s) + " s; starting anyway");
      }
    };
    wait_for_readers(imu_writer_, config_.wait_for_readers, "imu");
    wait_for_readers(pose_writer_, config_.wait_for_pose_readers, "pose");
    wait_for_readers(truth_writer_, config_.wait_for_truth_readers, "ground_truth");
    if (clock_.mode == runtime::ClockMode::kLockstep && !command_reader_.wait_for_matched(1, config_.discovery_timeout_s)) {
      log::warn(name_, "no rotor_command writer matched: lockstep will time out on every step");
    }
    const std::uint64_t end_ns =
        config_.duration_s > 0.0 ? static_cast<std::uint64_t>(config_.duration_s * 1e9 + 0.5) : UINT64_MAX;
    StepOutputs out;
    plant_.sample_initial(&out);
    publish(out);
    const std::uint64_t wall0 = clock::now_ns();
    std::uint64_t last_wall = wall0;
    std::uint64_t next_wall = wall0;
    while (running_ && plant_.time_ns() < end_ns) {
      RotorCommand command;
      std::uint64_t dt = step_ns_;
      if (clock_.mode == runtime::ClockMode::kLockstep) {
        const auto answer = await_answer(last_imu_.header().stamp_ns());
        if (!running_) break;
        if (answer) {
          command = *answer;
        } else {
          ++timeouts_;
          std::lock_guard<std::mutex> lock(mutex_);
          command = command_;
        }
      } else {
        next_wall += step_ns_;
        clock::sleep_until_ns(next_wall);
        const std::uint64_t now = clock::now_ns();
        dt = now - last_wall;
        last_wall = now;
        if (dt > step_ns_ + step_ns_ / 2) {
          ++overruns_;
          if (dt - step_ns_ > max_stall_ns_) max_stall_ns_ = dt - step_ns_;
        }
        if (now > next_wall + 100 * step_ns_) next_wall = now;  // after a long stall: no burst of catch-up steps
        std::lock_guard<std::mutex> lock(mutex_);
        command = command_;
      }
      plant_.step(dt, command, &out);
      publish(out);
      ++steps_;
      sim_time_ns_ = plant_.time_ns();
    }
    finished_ = plant_.time_ns() >= end_ns;
    const double wall_s = static_cast<double>(clock::now_ns() - wall0) * 1e-9;
    log::info(name_, "stopped at t = " + std::to_string(static_cast<double>(plant_.time_ns()) * 1e-9) + " s after " +
                         std::to_string(wall_s) + " s wall, " + std::to_string(timeouts_.load()) + " lockstep timeouts, " +
                         std::to_string(overruns_.load()) + " overruns");
    std::lock_guard<std::mutex> lock(mutex_);
    if (loop_latency_.count() > 0) {
      const auto us = [](std::uint64_t ns) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f", static_cast<double>(ns) * 1e-3);
        return std::string(text);
      };
      log::info(name_, "loop latency imu -> rotor_command back in the plant over " +
                           std::to_string(loop_latency_.count()) + " samples: p50 " + us(loop_latency_.percentile_ns(0.5)) +
                           " us, p99 " + us(loop_latency_.percentile_ns(0.99)) + " us, max " + us(loop_latency_.max_ns()) +
                           " us");
    }
  }

  std::string name_;
  PlantNodeConfig config_;
  runtime::ClockSettings clock_;
  Plant plant_;  // run() thread only
  std::uint64_t step_ns_;
  msg::ImuSample last_imu_;  // run() thread only
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  RotorCommand command_;               // guarded by mutex_
  SampleGate command_gate_;            // guarded by mutex_
  std::uint64_t command_stamp_ns_{0};  // guarded by mutex_
  bool have_command_{false};           // guarded by mutex_
  std::uint64_t imu_sent_stamp_ns_{UINT64_MAX}, imu_sent_ns_{0};  // guarded by mutex_: the newest IMU sample
  bool imu_answered_{false};                                      // guarded by mutex_
  LatencyHistogram loop_latency_;                                 // guarded by mutex_
  std::atomic<bool> running_{true}, finished_{false};
  std::atomic<std::uint64_t> steps_{0}, sim_time_ns_{0}, timeouts_{0}, resends_{0}, final_calls_{0}, last_calls_{0}, overruns_{0}, max_stall_ns_{0},
      bad_commands_{0}, faults_{0};
  std::thread thread_;
  dds::Writer<msg::ImuSample> imu_writer_;
  dds::Writer<msg::PoseMeasurement> pose_writer_;
  dds::Writer<msg::RotorSpeeds> speeds_writer_;
  dds::Writer<msg::GroundTruth> truth_writer_;
  dds::Reader<msg::RotorCommand> command_reader_;  // last: destroyed first
};
}  // namespace

std::unique_ptr<runtime::Component> make_plant_node(const runtime::ComponentContext& context,
                                                    const PlantNodeConfig& config) {
  return std::make_unique<PlantNode>(context, config);
}
}  // namespace mavstack::sim
