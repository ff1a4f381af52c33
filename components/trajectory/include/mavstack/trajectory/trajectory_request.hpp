#pragma once
// A trajectory request as the service and `mav traj` receive it: validation (every reason the service
// rejects a request for, each naming the field) and the planner facade. Pure C++/Eigen: no DDS, no YAML.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mavstack/trajectory/polynomial_planner.hpp"
#include "mavstack/trajectory/time_allocation.hpp"

namespace mavstack::trajectory {
struct WaypointRequest {
  Eigen::Vector3d position_W{Eigen::Vector3d::Zero()};  // m
  std::optional<double> yaw;                            // rad; absent: the previous yaw (0 at the start)
  /// Fixed velocity, acceleration, jerk, snap in W (m/s^n, n = 1..4). Absent: continuous (intermediate
  /// waypoints) or zero (first and last, at rest).
  std::array<std::optional<Eigen::Vector3d>, 4> derivatives_W;
};

struct TrajectoryRequest {
  std::vector<WaypointRequest> waypoints;
  Objective optimize{Objective::kJerk};
  int degree{10};
  DerivativeLimits limits;              // per axis x, y, z; infinity where not given
  std::vector<double> segment_times_s;  // M durations (s); empty: time allocation from the limits
};

/// Service options: what the service accepts at all.
struct TrajectoryServiceConfig {
  std::size_t max_segments{1000};  // > 0
  Eigen::Vector3d geofence_min_W{Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};  // m
  Eigen::Vector3d geofence_max_W{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())};   // m
  int max_allocation_iterations{100};  // > 0
};

/// Why a request was not planned. key is the request field at fault as a path ("degree",
/// "waypoints[3].position", "limits.velocity"), empty for the request as a whole.
struct Rejection {
  std::string key;
  std::string reason;
  std::string message() const { return key.empty() ? reason : key + ": " + reason; }
};

struct PlannedTrajectory {
  PiecewisePolynomial trajectory;  // rows x, y, z, yaw (unwrapped)
  double cost{0.0};                // Eq. (23), all four axes
  Objective optimize{Objective::kJerk};
  int degree{10};
  TimeAllocationReport allocation;  // zero unless durations came from the limits
};

/// Exactly one of plan and rejection is set.
struct PlanOutcome {
  std::optional<PlannedTrajectory> plan;
  std::optional<Rejection> rejection;
};

/// First reason the request cannot be planned, checked in this order: fewer than 2 waypoints, more
/// segments than config.max_segments, a non-finite value, a non-positive (or NaN) limit or segment
/// time, a waypoint outside the geofence, repeated consecutive waypoints (less than 1 um apart), a degree
/// outside minimum_degree()..kMaxDegree, a segment time count other than M, neither times nor
/// limits, a fixed derivative above its limit (time allocation only; fixed times ignore limits).
std::optional<Rejection> validate_request(const TrajectoryRequest& request, const TrajectoryServiceConfig& config);

/// Yaw per waypoint, unwrapped: each change is taken the short way across +-pi (Sec. IV plans yaw
/// as a fourth flat output). Missing yaw holds the previous one, 0 at the start.
std::vector<double> unwrapped_yaw(const std::vector<WaypointRequest>& waypoints);

/// The fixed-times problem of a (valid) request: rest at the ends unless derivatives are given.
PlanProblem to_problem(const TrajectoryRequest& request);

/// Validates, then plans with the request's times or with time allocation, and rejects a plan that misses
/// a fixed value or a continuity of Eqs. (24)-(25) beyond rounding (1e-6 of its terms' magnitudes), as
/// requests with distances or durations dozens of orders of magnitude apart do. Never throws for a bad
/// request: every failure is a Rejection.
PlanOutcome plan_trajectory(const TrajectoryRequest& request, const TrajectoryServiceConfig& config);

/// The first segment whose position leaves the geofence between its ends, if any. Certified, not
/// sampled: lo <= p(t) <= hi on an axis iff |p(t) - c| <= h (c the fence centre, h its half width),
/// and max |p(t) - c| is bounded by the same Bernstein bound the time scaling uses for its limits
/// (max_abs_derivative with n = 0), so no excursion between samples can be missed.
std::optional<Rejection> geofence_violation(const PiecewisePolynomial& trajectory, const TrajectoryServiceConfig& config);
}  // namespace mavstack::trajectory
