#pragma once
// TrajectoryRequest / TrajectoryReply messages <-> the planner facade (DDS-free, tested on their own).
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "mavstack/common/sample_gate.hpp"
#include "mavstack/msg/trajectory.h"
#include "mavstack/trajectory/trajectory_request.hpp"

namespace mavstack::trajectory {
/// Where the vehicle is, for requests with start_from_current.
struct CurrentReference {
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};
  double yaw{0.0};
};

/// The request as the planner takes it. Limits of 0 mean "no limit" in the message; negative ones are
/// passed on so that validation rejects them. Degree 0 means the default (10). start_from_current
/// prepends `current` as the first waypoint (rejected if there is none yet).
std::variant<TrajectoryRequest, Rejection> to_core(const msg::TrajectoryRequest& message,
                                                   const std::optional<CurrentReference>& current);

/// The message a ground station sends for `request` (no limit: 0; the degree as given).
msg::TrajectoryRequest to_msg(const TrajectoryRequest& request, std::uint64_t request_id, bool start_from_current,
                              std::uint64_t stamp_ns);

/// The service's "now", the time an accepted trajectory starts at. It is the vehicle's: the stamp of the
/// last vehicle state accepted by a SampleGate, so a state from the far future is never adopted as now
/// (a trajectory starting then would never start). A request stamped later than that state asks for a
/// later start (`mav fly` stamps each phase's request with the phase's start, seconds ahead) and gets it,
/// up to max_lead_ns ahead (the node: kMaxStartLeadNs); a request from further ahead starts now (counted). Without any state the
/// request's stamp is all there is.
class ServiceClock {
 public:
  explicit ServiceClock(std::uint64_t max_lead_ns) : max_lead_ns_(max_lead_ns) {}
  /// A vehicle state sample; true if accepted (its position is then the current one).
  bool on_state(std::uint64_t stamp_ns, std::uint64_t seq, bool finite);
  /// The start time of a trajectory planned now for a request stamped `request_stamp_ns`.
  std::uint64_t now(std::uint64_t request_stamp_ns);
  const SampleGateCounters& state_counters() const { return gate_.counters(); }
  std::uint64_t requests_future() const { return requests_future_; }

 private:
  SampleGate gate_;
  std::uint64_t max_lead_ns_;
  std::uint64_t requests_future_{0};
};

msg::TrajectoryReply make_reply(const msg::TrajectoryRequest& request, bool accepted, const std::string& reason,
                                std::uint64_t trajectory_id, double total_duration_s, std::uint64_t stamp_ns);
}  // namespace mavstack::trajectory
