#include "allocation_node.hpp"

#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>

#include "allocation_conversions.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/common/sample_gate.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/runtime/step_responder.hpp"

namespace mavstack::allocation {
AllocationNodeConfig load_allocation_node_config(const config::ConfigNode& node) {
  node.reject_unknown_keys({"vehicle"});
  AllocationNodeConfig c;
  c.vehicle_file = node.resolve_path(node.read_required<std::string>("vehicle"));
  c.setup = load_allocation_file(c.vehicle_file, &process_geometry_registry());
  return c;
}

namespace {
class AllocationNode : public runtime::Component {
 public:
  AllocationNode(const runtime::ComponentContext& ctx, const AllocationNodeConfig& config)
      : name_(ctx.instance_name),
        lockstep_(ctx.clock.mode == runtime::ClockMode::kLockstep),
        core_(make_allocator(config.setup)),
        output_writer_(ctx.participant, "rotor_command"),
        answers_(output_writer_),
        failure_reader_(ctx.participant, "rotor_failures",
                        [this](const msg::RotorFailureSet& f, const dds::SampleInfo&) { on_failures(f); }),
        input_reader_(ctx.participant, "angular_accel_thrust",
                      [this](const msg::AngularAccelThrust& u, const dds::SampleInfo&) { on_input(u); }) {}

  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"allocations", allocations_.load()}, {"saturated", saturated_.load()},
                  {"failure_sets", failure_sets_.load()}, {"attainable_axes", attainable_.load()}};
    std::lock_guard<std::mutex> lock(mutex_);
    append_gate_counters("angular_accel_thrust", input_counters_, &h.counters);
    h.counters.emplace_back("rotor_failures_bad_size", failures_bad_size_);
    if (failure_sets_.load() > 0 && attainable_.load() != 15u) {
      h.level = 1;
      h.message = "rotor failure: not every axis attainable";
    }
    return h;
  }

 private:
  void on_failures(const msg::RotorFailureSet& f) {
    // An event from an operator or a fault detector (its stamp may be unset): only its size is checked, a
    // set for another rotor count is not this vehicle's.
    std::string why;
    auto set = failed_set(f, core_.rotor_count(), &why);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!set) {
      ++failures_bad_size_;
      log::error(name_, "rotor failure set ignored: " + why);
      return;
    }
    pending_ = std::move(set);
  }

  void on_input(const msg::AngularAccelThrust& u) {
    // An input sent again (lockstep: the plant asked for its step again) gets the same rotor command.
    if (lockstep_ && answers_.repeat(u.header().stamp_ns())) return;
    const SampleVerdict v = input_gate_.check(u.header().stamp_ns(), u.header().seq(),
                                              all_finite(u.w_dot_cmd_B(), u.thrust_m_s2()), lockstep_);
    if (v == SampleVerdict::kNewTimeline) answers_.reset();  // the clock restarted
    Eigen::Vector4d request = to_core(u);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      input_counters_ = input_gate_.counters();
    }
    if (v == SampleVerdict::kNonFinite && last_request_) {
      // The step still gets its answer (lockstep waits for it), from the last accepted request: a NaN is
      // never flown.
      request = *last_request_;
    } else if (!accepted(v)) {
      return;  // duplicate, reordered, far future: not this step's answer
    } else {
      last_request_ = request;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_) {
        core_.set_failed_rotors(*pending_);
        pending_.reset();
        ++failure_sets_;
        log::warn(name_, "failed-rotor set applied");
      }
    }
    const AllocationResult r = core_.allocate(request);
    if (r.saturated) ++saturated_;
    attainable_ = r.attainable_axes;
    msg::RotorCommand out = to_msg(r, core_.rotor_count(), u);
    answers_.answer(u.header().stamp_ns(), out);
    ++allocations_;
  }

  std::string name_;
  bool lockstep_;  // the protocol re-sends inputs: the last one again is no duplicate
  Allocator core_;
  SampleGate input_gate_;                       // input thread only
  std::optional<Eigen::Vector4d> last_request_;  // input thread only: the last accepted u_i
  mutable std::mutex mutex_;
  std::optional<std::vector<bool>> pending_;  // guarded by mutex_
  std::uint64_t failures_bad_size_{0};        // guarded by mutex_
  SampleGateCounters input_counters_;         // guarded by mutex_: input_gate_'s, for health()
  std::atomic<std::uint64_t> allocations_{0}, saturated_{0}, failure_sets_{0}, attainable_{15};
  dds::Writer<msg::RotorCommand> output_writer_;
  runtime::StepResponder<msg::RotorCommand> answers_;  // input thread only
  dds::Reader<msg::RotorFailureSet> failure_reader_;  // readers last: destroyed first
  dds::Reader<msg::AngularAccelThrust> input_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_allocation_node(const runtime::ComponentContext& context,
                                                         const AllocationNodeConfig& config) {
  return std::make_unique<AllocationNode>(context, config);
}
}  // namespace mavstack::allocation
