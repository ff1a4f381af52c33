#pragma once
#include <memory>

#include "mavstack/runtime/component.hpp"
#include "mavstack/trajectory/trajectory_request.hpp"

namespace mavstack::trajectory {
/// Component "trajectory_service": plans requested trajectories (Sec. IV).
///   reads:  trajectory_request (msg::TrajectoryRequest), vehicle_state_decimated (msg::VehicleState: time, position)
///   writes: trajectory (msg::Trajectory, latched), trajectory_reply (msg::TrajectoryReply)
/// Every request gets a reply echoing its request_id. An accepted one is published with a new id, starting
/// now (ServiceClock: the last state accepted by its SampleGate, or a request stamped a little later); a
/// rejected one changes nothing: the active trajectory keeps flying. Config: max_segments, geofence {min, max}, max_allocation_iterations.
std::unique_ptr<runtime::Component> make_trajectory_service_node(const runtime::ComponentContext& context,
                                                                 const TrajectoryServiceConfig& config);
}  // namespace mavstack::trajectory
