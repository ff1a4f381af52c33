#include "position_control_node.hpp"

#include <atomic>
#include <mutex>
#include <optional>

#include "mavstack/common/log.hpp"
#include "mavstack/common/sample_gate.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/position_control/inversion_controller.hpp"
#include "mavstack/runtime/step_responder.hpp"
#include "position_control_conversions.hpp"
#include "trajectory_conversions.hpp"

namespace mavstack::position_control {
namespace {
class PositionControlNode : public runtime::Component {
 public:
  PositionControlNode(const runtime::ComponentContext& ctx, const InversionControllerConfig& config)
      : name_(ctx.instance_name),
        lockstep_(ctx.clock.mode == runtime::ClockMode::kLockstep),
        core_(config),
        command_writer_(ctx.participant, "rate_thrust_command"),
        command_answers_(command_writer_),
        reference_writer_(ctx.participant, "controller_reference"),
        trajectory_reader_(ctx.participant, "trajectory",
                           [this](const msg::Trajectory& t, const dds::SampleInfo&) { on_trajectory(t); }),
        state_reader_(ctx.participant, "vehicle_state",
                      [this](const msg::VehicleState& s, const dds::SampleInfo&) { on_state(s); }) {}

  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"updates", updates_.load()},
                  {"fallbacks", fallbacks_.load()},
                  {"trajectories", trajectories_.load()},
                  {"rejected_trajectories", rejected_.load()}};
    std::lock_guard<std::mutex> lock(slot_mutex_);
    append_gate_counters("vehicle_state", state_counters_, &h.counters);
    h.counters.emplace_back("trajectory_future", trajectory_future_);
    h.counters.emplace_back("trajectory_dropped", trajectory_dropped_);
    if (fallbacks_.load() > 0) {
      h.level = 1;
      h.message = "fallback commands issued";
    }
    return h;
  }

 private:
  void on_trajectory(const msg::Trajectory& message) {
    try {
      auto t = std::make_shared<const trajectory::StampedTrajectory>(trajectory::to_core(message));
      std::lock_guard<std::mutex> lock(slot_mutex_);
      // A start far ahead of the vehicle's time would never begin: the active trajectory keeps flying.
      if (state_stamp_ns_ && t->start_time_ns > *state_stamp_ns_ &&
          t->start_time_ns - *state_stamp_ns_ > trajectory::kMaxStartLeadNs) {
        ++trajectory_future_;
        log::error(name_, "trajectory " + std::to_string(message.trajectory_id()) + " ignored: starts " +
                              std::to_string(static_cast<double>(t->start_time_ns - *state_stamp_ns_) * 1e-9) +
                              " s after the latest state");
        return;
      }
      if (pending_) ++trajectory_dropped_;  // replaced before its start: never flown
      pending_ = std::move(t);
      ++trajectories_;
    } catch (const std::invalid_argument& e) {
      ++rejected_;
      log::error(name_, "trajectory " + std::to_string(message.trajectory_id()) + " ignored: " + e.what());
    }
  }

  void on_state(const msg::VehicleState& state) {
    // A state sent again (lockstep: the plant asked for its step again) gets the command computed for it.
    if (lockstep_ && command_answers_.repeat(state.header().stamp_ns())) return;
    const SampleVerdict verdict =
        state_gate_.check(state.header().stamp_ns(), state.header().seq(),
                          all_finite(state.p_W(), state.v_W(), state.q_WB(), state.w_B(), state.a_W()), lockstep_);
    if (verdict == SampleVerdict::kNewTimeline) command_answers_.reset();  // the clock restarted
    {
      std::lock_guard<std::mutex> lock(slot_mutex_);
      state_counters_ = state_gate_.counters();
      // Rejected (duplicate, reordered, far future, NaN): not flown and not answered; the rate loop's
      // watchdog and the lockstep protocol cover the missing command.
      if (!accepted(verdict)) return;
      state_stamp_ns_ = state.header().stamp_ns();
      // A trajectory takes over at its start time, not on arrival: until then the current reference holds,
      // so when a trajectory arrives (wall time) does not change a lockstep flight (simulated time).
      if (pending_ && state.header().stamp_ns() >= pending_->start_time_ns) active_ = std::move(pending_);
    }
    ActiveTrajectory reference;
    if (active_) reference = ActiveTrajectory{&active_->polynomial, active_->start_time_ns};
    const ControllerState input = to_core(state);
    const PositionCommand command = core_.update(input, reference);
    if (command.has(kFallback)) ++fallbacks_;
    msg::RateThrustCommand out = to_msg(command, state.header());
    command_answers_.answer(state.header().stamp_ns(), out);
    // After the command: the reference is for recordings and must not delay the loop.
    const std::uint64_t flying = (active_ && !command.has(kNoTrajectory)) ? active_->trajectory_id : 0;
    msg::ControllerReference ref = to_reference_msg(command, input, state.header(), flying);
    reference_writer_.publish(ref);
    ++updates_;
  }

  std::string name_;
  bool lockstep_;  // the protocol re-sends states: the last one again is no duplicate
  InversionController core_;
  SampleGate state_gate_;                                         // state thread only
  std::shared_ptr<const trajectory::StampedTrajectory> active_;   // core thread only
  mutable std::mutex slot_mutex_;
  std::shared_ptr<const trajectory::StampedTrajectory> pending_;  // guarded by slot_mutex_
  std::optional<std::uint64_t> state_stamp_ns_;                   // guarded: of the last accepted state
  SampleGateCounters state_counters_;                             // guarded: state_gate_'s, for health()
  std::uint64_t trajectory_future_{0}, trajectory_dropped_{0};    // guarded by slot_mutex_
  std::atomic<std::uint64_t> updates_{0}, fallbacks_{0}, trajectories_{0}, rejected_{0};
  dds::Writer<msg::RateThrustCommand> command_writer_;
  runtime::StepResponder<msg::RateThrustCommand> command_answers_;  // state thread only
  dds::Writer<msg::ControllerReference> reference_writer_;
  dds::Reader<msg::Trajectory> trajectory_reader_;  // readers last: destroyed first
  dds::Reader<msg::VehicleState> state_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_position_control_node(const runtime::ComponentContext& context,
                                                               const InversionControllerConfig& config) {
  return std::make_unique<PositionControlNode>(context, config);
}
}  // namespace mavstack::position_control
