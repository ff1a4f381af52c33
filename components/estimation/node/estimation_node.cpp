#include "estimation_node.hpp"

#include <atomic>
#include <mutex>
#include <optional>
#include <vector>

#include "estimation_conversions.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/decimated_writer.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/estimation/ekf.hpp"
#include "mavstack/msg/status.h"
#include "mavstack/runtime/step_responder.hpp"

namespace mavstack::estimation {
EstimationNodeConfig load_estimation_node_config(const config::ConfigNode& node) {
  EstimationNodeConfig c;
  c.ekf = load_ekf_config(node, {"ordered_inputs"});
  bool ordered = false;
  if (node.read_optional("ordered_inputs", &ordered)) c.ordered_inputs = ordered;
  return c;
}

namespace {
class EstimationNode : public runtime::Component {
 public:
  EstimationNode(const runtime::ComponentContext& ctx, const EstimationNodeConfig& config)
      : name_(ctx.instance_name),
        ordered_(config.ordered_inputs.value_or(ctx.clock.mode == runtime::ClockMode::kLockstep)),
        core_(config.ekf),
        state_writer_(ctx.participant, "vehicle_state"),
        state_answers_(state_writer_),
        decimated_writer_(ctx.participant, "vehicle_state_decimated"),
        reset_reader_(ctx.participant, "reset_request", [this](const msg::ResetRequest& r, const dds::SampleInfo&) {
          const std::string target = r.component_name().to_string();
          if (!target.empty() && target != name_) return;
          {
            std::lock_guard<std::mutex> lock(mutex_);
            core_.reset();
          }
          log::warn(name_, "reset on request " + std::to_string(r.request_id()) + ": re-initializing from the next poses");
        }),
        pose_reader_(ctx.participant, "pose", [this](const msg::PoseMeasurement& p, const dds::SampleInfo&) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (held_poses_.size() == kMaxHeldPoses) {
            held_poses_.erase(held_poses_.begin());
            ++poses_dropped_;
          }
          held_poses_.push_back(to_core(p));
          fuse_held_poses();
        }, pose_input(ordered_)),
        imu_reader_(ctx.participant, "imu", [this](const msg::ImuSample& imu, const dds::SampleInfo&) {
          const ImuInput input = to_core(imu);
          // The plant asks for a step again when its answer is late (lockstep_attempt > 0): the state first
          // published for it, not one that has since taken in a pose, so a re-sent step changes nothing. A
          // copy nobody asked for is the filter's to reject (a duplicate). imu callbacks never run
          // concurrently: only this one touches state_ and state_answers_ (written outside the lock).
          if (imu.lockstep_attempt() > 0 && state_answers_.repeat(input.stamp_ns)) return;
          {
            std::lock_guard<std::mutex> lock(mutex_);
            const StateEstimate& estimate = core_.add_imu(input);
            // Rejected (duplicate, reordered, far future, non-finite): nothing new to publish, and no answer
            // to a step the plant did not ask for.
            if (!accepted(core_.last_imu_verdict())) return;
            state_ = to_msg(estimate, imu.header());
          }
          state_answers_.answer(input.stamp_ns, state_);
          decimated_writer_.offer(state_);  // after the loop's own state: not in its latency
          std::lock_guard<std::mutex> lock(mutex_);
          published_imu_stamp_ns_ = input.stamp_ns;
          fuse_held_poses();
        }, inputs(ordered_)) {}

  runtime::ComponentHealth health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    const EkfStatistics& s = core_.statistics();
    runtime::ComponentHealth h;
    h.counters = {{"imu_samples", s.imu_samples},       {"imu_rejected", s.imu_rejected},
                  {"poses_fused", s.poses_fused},       {"poses_delayed", s.poses_delayed},
                  {"poses_outliers", s.poses_outliers}, {"poses_too_old", s.poses_too_old},
                  {"poses_future", s.poses_future},     {"poses_invalid", s.poses_invalid},
                  {"poses_duplicate", s.poses_duplicate}, {"poses_reordered", s.poses_reordered},
                  {"imu_spike_rejected", s.imu_spikes},
                  {"reinitializations", s.reinitializations}, {"resets", s.resets},
                  {"poses_dropped", poses_dropped_}};
    append_gate_counters("imu", s.imu_gate, &h.counters);
    const EstimatorMode mode = core_.estimate().mode;
    if (mode != EstimatorMode::kOk) {
      h.level = 1;
      h.message = mode == EstimatorMode::kInitializing ? "initializing" : "degraded: no pose, dead reckoning";
    }
    return h;
  }

 private:
  std::string name_;
  bool ordered_;
  // A pose stamped t goes to the filter once the state of the IMU sample stamped t (or the first after t) has
  // been published, whether the pose arrived before or after that sample (the plant sends both at once):
  // the states, and with them a lockstep flight, do not depend on which of the two topics DDS delivered
  // first. The filter fuses it at its stamp (Sec. II-A, delayed update), so the next state carries it, as
  // if it had been fused just before that state's IMU sample. Fusing between two states keeps the update
  // out of the control chain: composed in one process, the pose arrives after the chain has answered.
  void fuse_held_poses() {  // mutex_ held
    std::size_t used = 0;
    for (; published_imu_stamp_ns_ && used < held_poses_.size() && held_poses_[used].stamp_ns <= *published_imu_stamp_ns_;
         ++used) {
      core_.add_pose(held_poses_[used]);
    }
    held_poses_.erase(held_poses_.begin(), held_poses_.begin() + static_cast<long>(used));
  }

  // Ordered: the plant writes pose k before IMU k + 1, and the IMU and pose readers here get them in that
  // order, so pose k is fused before state k + 1 also across processes (see fuse_held_poses).
  static dds::EndpointOptions inputs(bool ordered) {
    dds::EndpointOptions o;
    o.in_write_order = ordered;
    return o;
  }
  // Unordered (data sharing), the pose reader has a DDS thread of its own: one real-time priority below the
  // process's, a pose update waits until the chain sharing its CPU has answered the IMU sample. Ordered, it
  // shares the imu reader's thread; composed, it runs in the plant's: both keep theirs.
  static dds::EndpointOptions pose_input(bool ordered) {
    dds::EndpointOptions o = inputs(ordered);
    o.listener_below_process_priority = !ordered;
    return o;
  }
  static constexpr std::size_t kMaxHeldPoses = 64;  // a few seconds of 20 Hz poses without IMU
  mutable std::mutex mutex_;  // guards core_ and held_poses_
  PoseImuEkf core_;
  std::vector<PoseInput> held_poses_;  // in arrival order (= stamp order from one source)
  std::uint64_t poses_dropped_{0};     // held poses displaced by newer ones (no IMU for kMaxHeldPoses poses)
  std::optional<std::uint64_t> published_imu_stamp_ns_;  // of the newest state published
  msg::VehicleState state_;                               // imu thread only: the state being answered
  dds::Writer<msg::VehicleState> state_writer_;
  runtime::StepResponder<msg::VehicleState> state_answers_;  // imu thread only
  dds::DecimatedWriter<msg::VehicleState> decimated_writer_;  // imu thread only
  dds::Reader<msg::ResetRequest> reset_reader_;
  dds::Reader<msg::PoseMeasurement> pose_reader_;  // readers last: destroyed first
  dds::Reader<msg::ImuSample> imu_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_estimation_node(const runtime::ComponentContext& context,
                                                         const EstimationNodeConfig& config) {
  return std::make_unique<EstimationNode>(context, config);
}
}  // namespace mavstack::estimation
