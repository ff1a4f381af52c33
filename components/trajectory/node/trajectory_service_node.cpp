#include "trajectory_service_node.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <optional>

#include "mavstack/common/eigen_arrays.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/state.h"
#include "trajectory_conversions.hpp"
#include "trajectory_service_conversions.hpp"

namespace mavstack::trajectory {
namespace {
class TrajectoryServiceNode : public runtime::Component {
 public:
  TrajectoryServiceNode(const runtime::ComponentContext& ctx, const TrajectoryServiceConfig& config)
      : name_(ctx.instance_name),
        config_(config),
        trajectory_writer_(ctx.participant, "trajectory"),
        reply_writer_(ctx.participant, "trajectory_reply"),
        // The state only answers requests (where from, and now): 50 Hz is plenty, and 1 kHz would wake
        // this process at every sample of the loop.
        state_reader_(ctx.participant, "vehicle_state_decimated",
                      [this](const msg::VehicleState& s, const dds::SampleInfo&) { on_state(s); }),
        request_reader_(ctx.participant, "trajectory_request",
                        [this](const msg::TrajectoryRequest& r, const dds::SampleInfo&) { on_request(r); }) {}

  runtime::ComponentHealth health() const override {
    runtime::ComponentHealth h;
    h.counters = {{"requests", requests_.load()}, {"accepted", accepted_.load()}, {"rejected", rejected_.load()},
                  {"active_trajectory", active_id_.load()}};
    std::lock_guard<std::mutex> lock(mutex_);
    append_gate_counters("vehicle_state", clock_.state_counters(), &h.counters);
    h.counters.emplace_back("trajectory_request_future", clock_.requests_future());
    return h;
  }

 private:
  void on_state(const msg::VehicleState& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    // A state from the far future (or NaN) is not the vehicle's time or place: the last accepted one stays.
    if (!clock_.on_state(s.header().stamp_ns(), s.header().seq(), all_finite(s.p_W(), s.q_WB()))) return;
    const Eigen::Quaterniond q = to_quaternion(s.q_WB());
    const Eigen::Vector3d x_B = q * Eigen::Vector3d::UnitX();
    current_ = CurrentReference{to_eigen(s.p_W()), std::atan2(x_B.y(), x_B.x())};
  }

  void on_request(const msg::TrajectoryRequest& message) {
    ++requests_;
    std::optional<CurrentReference> current;
    std::uint64_t now = message.header().stamp_ns();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      current = current_;
      now = clock_.now(now);
    }
    auto request = to_core(message, current);
    if (auto* rejection = std::get_if<Rejection>(&request)) return reject(message, rejection->message(), now);
    const PlanOutcome outcome = plan_trajectory(std::get<TrajectoryRequest>(request), config_);
    if (outcome.rejection) return reject(message, outcome.rejection->message(), now);
    const PlannedTrajectory& plan = *outcome.plan;
    StampedTrajectory stamped{plan.trajectory, now, next_id_ + 1, message.request_id()};
    msg::Trajectory out;
    try {
      out = to_msg(stamped, now);
    } catch (const std::invalid_argument& e) {
      return reject(message, e.what(), now);
    }
    ++next_id_;
    trajectory_writer_.publish(out);
    active_id_ = next_id_;
    ++accepted_;
    char summary[160];
    std::snprintf(summary, sizeof summary, "planned %zu segments, %.3f s, degree %d, cost %.6g",
                  plan.trajectory.segment_count(), plan.trajectory.duration(), plan.degree, plan.cost);
    msg::TrajectoryReply reply = make_reply(message, true, summary, next_id_, plan.trajectory.duration(), now);
    reply_writer_.publish(reply);
    log::info(name_, "request " + std::to_string(message.request_id()) + ": trajectory " + std::to_string(next_id_) +
                         " " + summary);
  }

  void reject(const msg::TrajectoryRequest& message, const std::string& reason, std::uint64_t now) {
    ++rejected_;
    msg::TrajectoryReply reply = make_reply(message, false, reason, 0, 0.0, now);
    reply_writer_.publish(reply);
    log::warn(name_, "request " + std::to_string(message.request_id()) + " rejected: " + reason);
  }

  std::string name_;
  TrajectoryServiceConfig config_;
  mutable std::mutex mutex_;
  std::optional<CurrentReference> current_;  // guarded by mutex_
  ServiceClock clock_{kMaxStartLeadNs};      // guarded by mutex_
  std::uint64_t next_id_{0};                 // request thread only
  std::atomic<std::uint64_t> requests_{0}, accepted_{0}, rejected_{0}, active_id_{0};
  dds::Writer<msg::Trajectory> trajectory_writer_;
  dds::Writer<msg::TrajectoryReply> reply_writer_;
  dds::Reader<msg::VehicleState> state_reader_;  // readers last: destroyed first
  dds::Reader<msg::TrajectoryRequest> request_reader_;
};
}  // namespace

std::unique_ptr<runtime::Component> make_trajectory_service_node(const runtime::ComponentContext& context,
                                                                 const TrajectoryServiceConfig& config) {
  return std::make_unique<TrajectoryServiceNode>(context, config);
}
}  // namespace mavstack::trajectory
