#include "rate_control_node.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>

#include "mavstack/common/eigen_arrays.hpp"
#include "mavstack/common/imu_spike_filter.hpp"
#include "mavstack/common/sample_gate.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/rate_control/rate_controller.hpp"
#include "mavstack/runtime/lockstep.hpp"
#include "mavstack/runtime/step_responder.hpp"
#include "rate_control_conversions.hpp"

namespace mavstack::rate_control {
RateControlNodeConfig load_rate_control_node_config(const config::ConfigNode& node) {
  node.reject_unknown_keys({"controller", "controller_file", "trigger", "command_suffix"});
  RateControlNodeConfig c;
  node.check(!(node.has("controller") && node.has("controller_file")), "controller_file",
             "give either controller or controller_file, not both");
  if (node.has("controller")) c.controller = load_rate_controller_config(node.child("controller"));
  if (node.has("controller_file")) {
    const std::string path = node.resolve_path(node.read_required<std::string>("controller_file"));
    c.controller = load_rate_controller_config(config::ConfigNode::load_file(path));
  }
  std::string trigger;
  if (node.read_optional("trigger", &trigger)) {
    node.check(trigger == "imu" || trigger == "command", "trigger", "expected imu or command, got '" + trigger + "'");
    c.trigger = trigger == "imu" ? RateTrigger::kImu : RateTrigger::kCommand;
  }
  node.read_optional("command_suffix", &c.command_suffix);
  node.check(c.command_suffix.empty() || c.command_suffix.front() == '/', "command_suffix", "must start with '/'");
  return c;
}

namespace {
class RateControlNode : public runtime::Component {
 public:
  RateControlNode(const runtime::ComponentContext& ctx, const RateControlNodeConfig& config)
      : trigger_(config.trigger.value_or(ctx.clock.mode == runtime::ClockMode::kLockstep ? RateTrigger::kCommand
                                                                                             : RateTrigger::kImu)),
        lockstep_(ctx.clock.mode == runtime::ClockMode::kLockstep),
        core_(config.controller),
        watchdog_(config.controller),
        output_writer_(ctx.participant, "angular_accel_thrust"),
        answers_(output_writer_),
        command_reader_(ctx.participant, "rate_thrust_command",
                        [this](const msg::RateThrustCommand& c, const dds::SampleInfo&) { on_command(c); },
                        dds::EndpointOptions{config.command_suffix, ""}),
        state_reader_(ctx.participant, "vehicle_state",
                      [this](const msg::VehicleState& s, const dds::SampleInfo&) {
                        std::lock_guard<std::mutex> lock(mutex_);
                        // Only the bias and the attitude are used, but a state with any NaN is not trusted.
                        const SampleVerdict v = state_gate_.check(
                            s.header().stamp_ns(), s.header().seq(),
                            all_finite(s.q_WB(), s.w_B(), s.gyro_bias_B(), s.p_W(), s.v_W()), lockstep_);
                        if (!accepted(v) && v != SampleVerdict::kRepeat) return;  // the last accepted terms stand
                        terms_ = estimator_terms(s);
                        terms_stamp_ = s.header().stamp_ns();
                        if (trigger_ == RateTrigger::kCommand) answer_if_complete_locked();
                      }),
        imu_reader_(ctx.participant, "imu", [this](const msg::ImuSample& imu, const dds::SampleInfo&) { on_imu(imu); }) {}

  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"updates", updates_.load()}, {"fallbacks", fallbacks_.load()}};
    std::lock_guard<std::mutex> lock(mutex_);
    append_gate_counters("imu", imu_gate_.counters(), &h.counters);
    h.counters.emplace_back("imu_dropped", imu_dropped_);
    h.counters.emplace_back("imu_spike_rejected", spike_filter_.spikes());
    append_gate_counters("vehicle_state", state_gate_.counters(), &h.counters);
    append_gate_counters("rate_thrust_command", command_gate_.counters(), &h.counters);
    if (fallbacks_.load() > 0) {
      h.level = 1;
      h.message = "fallback (stale or missing rate command) used";
    }
    return h;
  }

 private:
  void on_command(const msg::RateThrustCommand& c) {
    std::lock_guard<std::mutex> lock(mutex_);
    const SampleVerdict v = command_gate_.check(c.header().stamp_ns(), c.header().seq(),
                                                all_finite(c.w_cmd_B(), c.thrust_m_s2()), lockstep_);
    if (!accepted(v) && v != SampleVerdict::kRepeat) return;  // the last accepted command stands (watchdog)
    command_ = to_core(c);
    if (trigger_ == RateTrigger::kCommand) answer_if_complete_locked();
  }

  void on_imu(const msg::ImuSample& imu) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::uint64_t stamp = imu.header().stamp_ns();
    const bool resent = imu.lockstep_attempt() > 0;
    // Answered, and asked again: the answer was lost (best effort) or is late; the same answer again.
    if (resent && answers_.repeat(stamp)) return;
    const SampleVerdict v =
        imu_gate_.check(stamp, imu.header().seq(), all_finite(imu.gyro_B(), imu.accel_B()), resent);
    if (!accepted(v) && v != SampleVerdict::kRepeat) return;  // not flown; the next sample is
    if (v == SampleVerdict::kNewTimeline) start_over_locked();
    // A spike is flown as the previous sample (mavstack/common/imu_spike_filter.hpp): one glitched gyro
    // sample would otherwise command a full-authority angular acceleration for a step. A re-sent step is
    // flown as it was the first time.
    // A re-sent step keeps the values flown the first time, and its own lockstep call.
    if (v != SampleVerdict::kRepeat || flown_stamp_ != stamp) {
      flown_gyro_ = to_eigen(imu.gyro_B());
      flown_accel_ = to_eigen(imu.accel_B());
      spike_filter_.filter(&flown_gyro_, &flown_accel_);
      flown_stamp_ = stamp;
    }
    msg::ImuSample flown = imu;
    for (std::size_t i = 0; i < 3; ++i) {
      flown.gyro_B()[i] = flown_gyro_[static_cast<Eigen::Index>(i)];
      flown.accel_B()[i] = flown_accel_[static_cast<Eigen::Index>(i)];
    }
    on_filtered_imu_locked(flown, stamp);
  }

  void on_filtered_imu_locked(const msg::ImuSample& imu, std::uint64_t stamp) {
    if (trigger_ == RateTrigger::kImu) return compute_locked(imu);
    // A re-send of a step whose first send was lost is that step's sample too.
    if (next_imu_ == 0 || recent_imu_[(next_imu_ - 1) % recent_imu_.size()].header().stamp_ns() != stamp) {
      msg::ImuSample& slot = recent_imu_[next_imu_ % recent_imu_.size()];
      if (next_imu_ >= recent_imu_.size() && !answers_.answered(slot.header().stamp_ns())) ++imu_dropped_;
      slot = imu;
      ++next_imu_;
    }
    // A silent outer loop or estimator is answered with what there is when the plant says so (lockstep.hpp),
    // never earlier, which would race the command or the state of this very step.
    const auto call = static_cast<runtime::LockstepCall>(imu.lockstep_call());
    if (call != runtime::LockstepCall::kRequest && !answers_.answered(stamp) &&
        runtime::answer_with_fallback(call, command_reader_.matched() > 0 && state_reader_.matched() > 0)) {
      return compute_locked(imu);
    }
    answer_if_complete_locked();
  }

  // Lockstep (command trigger): the answer to step k uses the IMU sample, the command and the estimator
  // terms (bias, attitude) of stamp k, whichever of the three topics arrives last, so that the output
  // does not depend on delivery order (one process or several give the same flight).
  void answer_if_complete_locked() {
    if (!command_.present || answered_locked(command_.stamp_ns)) return;
    if (!terms_stamp_ || *terms_stamp_ < command_.stamp_ns) return;
    // Only the slots filled so far: an empty one reads as a sample stamped 0, the first step's stamp.
    for (std::size_t i = 0; i < std::min(next_imu_, recent_imu_.size()); ++i) {
      if (recent_imu_[i].header().stamp_ns() == command_.stamp_ns) return compute_locked(recent_imu_[i]);
    }
  }

  bool answered_locked(std::uint64_t stamp) const { return answers_.answered(stamp); }

  // The IMU clock restarted (a new timeline): nothing kept belongs to it. The command and the state gates
  // follow on their own samples.
  void start_over_locked() {
    next_imu_ = 0;
    spike_filter_.reset();
    answers_.reset();
    command_ = StampedRateCommand{};
    terms_ = EstimatorTerms{};
    terms_stamp_.reset();
  }

  void compute_locked(const msg::ImuSample& imu) {
    const std::uint64_t stamp = imu.header().stamp_ns();
    const CommandSelection selected =
        terms_.present ? watchdog_.select(command_, stamp, terms_.q_WB) : watchdog_.select(command_, stamp);
    const RateOutput out = core_.update(selected.command, corrected_rates(imu, terms_));
    const bool fallback = selected.fallback() || out.fallback;
    if (fallback) ++fallbacks_;
    msg::AngularAccelThrust answer = to_msg(out, imu.header(), fallback);
    answers_.answer(stamp, answer);
    ++updates_;
  }

  RateTrigger trigger_;
  bool lockstep_;  // the protocol re-sends samples: the last one again is no duplicate
  RateController core_;
  CommandWatchdog watchdog_;
  mutable std::mutex mutex_;  // guards everything below and the core calls
  StampedRateCommand command_;
  EstimatorTerms terms_;
  std::optional<std::uint64_t> terms_stamp_;  // stamp of the state terms_ came from
  std::array<msg::ImuSample, 16> recent_imu_{};  // command trigger: the samples awaiting their answer
  std::size_t next_imu_{0};
  std::uint64_t imu_dropped_{0};  // overwritten in recent_imu_ before being answered
  SampleGate imu_gate_, state_gate_, command_gate_;
  ImuSpikeFilter spike_filter_;
  std::uint64_t flown_stamp_{0};  // the last sample's stamp and its values as flown (after the filter)
  Eigen::Vector3d flown_gyro_{Eigen::Vector3d::Zero()}, flown_accel_{Eigen::Vector3d::Zero()};
  std::atomic<std::uint64_t> updates_{0}, fallbacks_{0};
  dds::Writer<msg::AngularAccelThrust> output_writer_;
  runtime::StepResponder<msg::AngularAccelThrust> answers_;  // guarded by mutex_
  dds::Reader<msg::RateThrustCommand> command_reader_;  // readers last: destroyed first
  dds::Reader<msg::VehicleState> state_reader_;
  dds::Reader<msg::ImuSample> imu_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_rate_control_node(const runtime::ComponentContext& context,
                                                           const RateControlNodeConfig& config) {
  return std::make_unique<RateControlNode>(context, config);
}
}  // namespace mavstack::rate_control
