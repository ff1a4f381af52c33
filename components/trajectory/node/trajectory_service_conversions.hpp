#pragma once
// TrajectoryRequest / TrajectoryReply messages <-> the planner facade (DDS-free, tested on their own).
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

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

msg::TrajectoryReply make_reply(const msg::TrajectoryRequest& request, bool accepted, const std::string& reason,
                                std::uint64_t trajectory_id, double total_duration_s, std::uint64_t stamp_ns);
}  // namespace mavstack::trajectory
