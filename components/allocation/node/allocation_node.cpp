#include "allocation_node.hpp"

#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>

#include "allocation_conversions.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/log.hpp"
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
    if (failure_sets_.load() > 0 && attainable_.load() != 15u) {
      h.level = 1;
      h.message = "rotor failure: not every axis attainable";
    }
    return h;
  }

 private:
  void on_failures(const msg::RotorFailureSet& f) {
    std::string why;
    auto set = failed_set(f, core_.rotor_count(), &why);
    if (!set) {
      log::error(name_, "rotor failure set ignored: " + why);
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(set);
  }

  void on_input(const msg::AngularAccelThrust& u) {
    // An input sent again (lockstep: the plant asked for its step again) gets the same rotor command.
    if (answers_.repeat(u.header().stamp_ns())) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_) {
        core_.set_failed_rotors(*pending_);
        pending_.reset();
        ++failure_sets_;
        log::warn(name_, "failed-rotor set applied");
      }
    }
    const AllocationResult r = core_.allocate(to_core(u));
    if (r.saturated) ++saturated_;
    attainable_ = r.attainable_axes;
    msg::RotorCommand out = to_msg(r, core_.rotor_count(), u);
    answers_.answer(u.header().stamp_ns(), out);
    ++allocations_;
  }

  std::string name_;
  Allocator core_;
  std::mutex mutex_;
  std::optional<std::vector<bool>> pending_;  // guarded by mutex_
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
