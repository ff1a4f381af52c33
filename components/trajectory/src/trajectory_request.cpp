#include "mavstack/trajectory/trajectory_request.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mavstack/trajectory/segment_extrema.hpp"

namespace mavstack::trajectory {
namespace {
constexpr double kPi = 3.14159265358979323846;
// Consecutive waypoints closer than this are one point: a segment of 1e-43 m (found by fuzzing) plans in
// subnormal numbers, where the solve loses its relative accuracy and the joints are no longer continuous.
constexpr double kMinWaypointSpacing = 1e-6;  // m
constexpr const char* kDerivativeKeys[4] = {"velocity", "acceleration", "jerk", "snap"};
// Physical plausibility of a request for a micro aerial vehicle (docs/ROBUSTNESS.md), checked whatever the
// geofence. Outside these, planning works in magnitudes where T^10 overflows or rounding swamps the
// constraints (fuzz_trajectory: a waypoint at 1.1e31 m planned a segment of 1.4e31 s whose derivative
// bounds are infinite). Inside, durations stay within [1e-3 s, 1e8 s] and every power of them finite.
constexpr double kMaxAbsPosition = 1e5;          // m from the origin of W
constexpr double kMinLimit = 1e-3, kMaxLimit = 1e4;  // m/s^n, each finite limit and fixed derivative
constexpr double kMinSegmentTime = 1e-3, kMaxSegmentTime = 1e5;  // s

std::string range(double lo, double hi, const char* unit) {
  std::ostringstream s;
  s << "[" << lo << ", " << hi << "] " << unit;
  return s.str();
}

std::string waypoint_key(std::size_t k, const char* field) {
  return "waypoints[" + std::to_string(k) + "]." + field;
}

std::string format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string vec(const Eigen::Vector3d& v) { return "[" + format(v.x()) + ", " + format(v.y()) + ", " + format(v.z()) + "]"; }
}  // namespace

std::optional<Rejection> validate_request(const TrajectoryRequest& request, const TrajectoryServiceConfig& config) {
  const auto& wps = request.waypoints;
  if (wps.size() < 2) return Rejection{"waypoints", "need at least 2 waypoints, got " + std::to_string(wps.size())};
  const std::size_t segments = wps.size() - 1;
  if (segments > config.max_segments) {
    return Rejection{"waypoints", std::to_string(segments) + " segments exceed the maximum of " +
                                      std::to_string(config.max_segments)};
  }
  for (std::size_t k = 0; k < wps.size(); ++k) {
    if (!wps[k].position_W.allFinite()) return Rejection{waypoint_key(k, "position"), "must be finite"};
    if (wps[k].position_W.cwiseAbs().maxCoeff() > kMaxAbsPosition) {
      return Rejection{waypoint_key(k, "position"), vec(wps[k].position_W) + ": each coordinate must be in " +
                                                        range(-kMaxAbsPosition, kMaxAbsPosition, "m")};
    }
    if (wps[k].yaw && !std::isfinite(*wps[k].yaw)) return Rejection{waypoint_key(k, "yaw"), "must be finite"};
    for (int n = 0; n < 4; ++n) {
      const auto& d = wps[k].derivatives_W[static_cast<std::size_t>(n)];
      if (d && !d->allFinite()) return Rejection{waypoint_key(k, kDerivativeKeys[n]), "must be finite"};
      if (d && d->cwiseAbs().maxCoeff() > kMaxLimit) {
        return Rejection{waypoint_key(k, kDerivativeKeys[n]),
                         vec(*d) + ": each component must be in " + range(-kMaxLimit, kMaxLimit, "m/s^n")};
      }
    }
  }
  for (int n = 0; n < 4; ++n) {
    const double l = request.limits.max[static_cast<std::size_t>(n)];
    if (std::isnan(l) || !(l > 0.0)) return Rejection{std::string("limits.") + kDerivativeKeys[n], "must be > 0"};
    if (std::isfinite(l) && (l < kMinLimit || l > kMaxLimit)) {
      return Rejection{std::string("limits.") + kDerivativeKeys[n],
                       "must be in " + range(kMinLimit, kMaxLimit, "m/s^n") + " or unset, got " + format(l)};
    }
  }
  for (std::size_t m = 0; m < request.segment_times_s.size(); ++m) {
    const double t = request.segment_times_s[m];
    if (!(std::isfinite(t) && t >= kMinSegmentTime && t <= kMaxSegmentTime)) {
      return Rejection{"segment_times[" + std::to_string(m) + "]",
                       "must be in " + range(kMinSegmentTime, kMaxSegmentTime, "s") + ", got " + format(t)};
    }
  }
  for (std::size_t k = 0; k < wps.size(); ++k) {
    const Eigen::Vector3d& p = wps[k].position_W;
    if ((p.array() < config.geofence_min_W.array()).any() || (p.array() > config.geofence_max_W.array()).any()) {
      return Rejection{waypoint_key(k, "position"), vec(p) + " is outside the geofence " + vec(config.geofence_min_W) +
                                                        " .. " + vec(config.geofence_max_W)};
    }
    if (k > 0 && (p - wps[k - 1].position_W).norm() < kMinWaypointSpacing) {
      return Rejection{waypoint_key(k, "position"), "repeats the previous waypoint " + vec(p)};
    }
  }
  const int min_degree = minimum_degree(wps.size());
  if (request.degree < min_degree) {
    return Rejection{"degree", std::to_string(request.degree) + " is below the minimum " + std::to_string(min_degree) +
                                   " for " + std::to_string(wps.size()) +
                                   " waypoints (rest at both ends and continuity up to snap need D >= 9 with 2 "
                                   "waypoints, 7 with 3 or 4, 6 with 5 or more)"};
  }
  if (request.degree > kMaxDegree) {
    return Rejection{"degree", std::to_string(request.degree) + " is above the maximum " + std::to_string(kMaxDegree)};
  }
  const int o = static_cast<int>(request.optimize);
  if (o < 1 || o > 4) return Rejection{"optimize", "unknown objective"};
  if (!request.segment_times_s.empty()) {
    if (request.segment_times_s.size() != segments) {
      return Rejection{"segment_times", "expected " + std::to_string(segments) + " durations (one per segment), got " +
                                            std::to_string(request.segment_times_s.size())};
    }
  } else {
    if (!request.limits.any()) return Rejection{"", "give segment_times or at least one limit (velocity, acceleration, jerk, snap)"};
    for (std::size_t k = 0; k < wps.size(); ++k) {
      for (int n = 0; n < 4; ++n) {
        const auto& d = wps[k].derivatives_W[static_cast<std::size_t>(n)];
        const double l = request.limits.max[static_cast<std::size_t>(n)];
        if (d && d->cwiseAbs().maxCoeff() > l) {
          return Rejection{waypoint_key(k, kDerivativeKeys[n]), vec(*d) + " exceeds the limit " + format(l)};
        }
      }
    }
  }
  return std::nullopt;
}

namespace {
// Derivatives 0..4 of one axis of a segment at local time t, and the sums of their terms' magnitudes: the
// scale a rounding error in them is relative to.
void joint_values(const Segment& s, int axis, double t, double* value, double* scale) {
  const Eigen::VectorXd c = s.coefficients.row(axis).transpose();
  const Eigen::VectorXd a = c.cwiseAbs();
  evaluate_derivatives(c.data(), static_cast<int>(c.size()), t, value, kJointValues);
  evaluate_derivatives(a.data(), static_cast<int>(a.size()), t, scale, kJointValues);
}

// The first joint where the solution misses Eqs. (24)-(25) by more than rounding: a fixed value or a
// continuity. Requests whose distances or durations lie dozens of orders of magnitude apart (found by
// fuzz_trajectory: a waypoint at 1.6e69 m) solve to finite coefficients that no longer meet them.
std::optional<std::size_t> inexact_joint(const PlanProblem& problem, const PiecewisePolynomial& trajectory) {
  constexpr double kRelTol = 1e-6;  // of the terms' magnitudes
  constexpr double kAbsTol = 1e-12;  // m, m/s^n: below any physical meaning
  const auto& segs = trajectory.segments();
  const auto close = [](double a, double b, double scale) { return std::abs(a - b) <= kRelTol * scale + kAbsTol; };
  for (std::size_t k = 0; k < problem.waypoints.size(); ++k) {
    for (int axis = 0; axis < kAxes; ++axis) {
      const JointConstraint& c = problem.waypoints[k][static_cast<std::size_t>(axis)];
      double before[kJointValues], sb[kJointValues], after[kJointValues], sa[kJointValues];
      if (k > 0) joint_values(segs[k - 1], axis, segs[k - 1].duration_s, before, sb);
      if (k < segs.size()) joint_values(segs[k], axis, 0.0, after, sa);
      for (int n = 0; n < kJointValues; ++n) {
        const double target = c.value[static_cast<std::size_t>(n)];
        const bool fixed = c.fixed[static_cast<std::size_t>(n)];
        if (k > 0 && fixed && !close(before[n], target, std::max(sb[n], std::abs(target)))) return k;
        if (k < segs.size() && fixed && !close(after[n], target, std::max(sa[n], std::abs(target)))) return k;
        if (k > 0 && k < segs.size() && !close(before[n], after[n], std::max(sb[n], sa[n]))) return k;
      }
    }
  }
  return std::nullopt;
}
}  // namespace

std::vector<double> unwrapped_yaw(const std::vector<WaypointRequest>& waypoints) {
  std::vector<double> out(waypoints.size(), 0.0);
  double previous = 0.0;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (waypoints[k].yaw) {
      if (k == 0) {
        previous = *waypoints[k].yaw;
      } else {
        // Change wrapped to [-pi, pi): the short way round.
        const double delta = *waypoints[k].yaw - previous;
        previous += delta - 2.0 * kPi * std::floor((delta + kPi) / (2.0 * kPi));
      }
    }
    out[k] = previous;
  }
  return out;
}

PlanProblem to_problem(const TrajectoryRequest& request) {
  const auto& wps = request.waypoints;
  const std::vector<double> yaw = unwrapped_yaw(wps);
  PlanProblem p;
  p.durations_s = request.segment_times_s;
  p.waypoints.resize(wps.size());
  for (std::size_t k = 0; k < wps.size(); ++k) {
    const bool end = k == 0 || k + 1 == wps.size();
    for (int axis = 0; axis < kAxes; ++axis) {
      JointConstraint& c = p.waypoints[k][static_cast<std::size_t>(axis)];
      c.value[0] = axis < 3 ? wps[k].position_W(axis) : yaw[k];
      for (int n = 1; n < kJointValues; ++n) {
        const auto& d = wps[k].derivatives_W[static_cast<std::size_t>(n - 1)];
        const bool given = axis < 3 && d.has_value();
        c.fixed[static_cast<std::size_t>(n)] = end || given;  // Eq. (24): rest at the ends unless given
        c.value[static_cast<std::size_t>(n)] = given ? (*d)(axis) : 0.0;
      }
    }
  }
  return p;
}

PlanOutcome plan_trajectory(const TrajectoryRequest& request, const TrajectoryServiceConfig& config) {
  PlanOutcome out;
  if (auto rejection = validate_request(request, config)) {
    out.rejection = std::move(rejection);
    return out;
  }
  try {
    const PolynomialPlanner planner(request.degree, request.optimize);
    PlannedTrajectory planned;
    planned.optimize = request.optimize;
    planned.degree = request.degree;
    PlanResult result;
    if (request.segment_times_s.empty()) {
      TimeAllocationOptions options;
      options.max_iterations = config.max_allocation_iterations;
      result = allocate_times(planner, to_problem(request), request.limits, options, &planned.allocation);
    } else {
      result = planner.plan(to_problem(request));
    }
    if (const auto k = inexact_joint(to_problem(request), result.trajectory)) {
      out.rejection = Rejection{waypoint_key(*k, "position"),
                                "the plan misses its constraints here beyond rounding: distances or durations too far "
                                "apart in magnitude"};
      return out;
    }
    if (!std::isfinite(result.cost)) {  // finite coefficients whose integrated derivative overflows (fuzz_trajectory)
      out.rejection = Rejection{"", "the plan's cost overflows (" + format(result.cost) +
                                        "): distances or durations too extreme to plan"};
      return out;
    }
    if (auto fence = geofence_violation(result.trajectory, config)) {
      out.rejection = std::move(fence);
      return out;
    }
    planned.trajectory = std::move(result.trajectory);
    planned.cost = result.cost;
    out.plan = std::move(planned);
  } catch (const std::exception& e) {
    out.rejection = Rejection{"", e.what()};
  }
  return out;
}
std::optional<Rejection> geofence_violation(const PiecewisePolynomial& trajectory, const TrajectoryServiceConfig& config) {
  constexpr double kTol = 1e-6;  // as TimeAllocationOptions::extrema_tol: the bound is at most this much high
  constexpr char kAxis[] = {'x', 'y', 'z'};
  const Eigen::Vector3d centre = 0.5 * (config.geofence_min_W + config.geofence_max_W);
  const Eigen::Vector3d half = 0.5 * (config.geofence_max_W - config.geofence_min_W);
  for (std::size_t m = 0; m < trajectory.segment_count(); ++m) {
    const Segment& s = trajectory.segments()[m];
    for (int axis = 0; axis < 3; ++axis) {
      const double reach = max_abs_derivative(s, axis, 0, kTol, centre(axis));
      // Touching the fence is allowed (a take-off from the floor z = min); the bound's own tolerance is
      // accepted with it: at most 1e-6 of the half width beyond the fence.
      if (reach <= half(axis) * (1.0 + kTol) + 1e-12) continue;
      // Name the side: the sign of p - c at the largest of a fine sample (the bound says how far).
      double extreme = 0.0;
      for (int i = 0; i <= 256; ++i) {
        const double t = s.duration_s * i / 256.0;
        double v = 0.0;
        for (Eigen::Index k = s.coefficients.cols() - 1; k >= 0; --k) v = v * t + s.coefficients(axis, k);
        v -= centre(axis);
        if (std::abs(v) > std::abs(extreme)) extreme = v;
      }
      const double bound = centre(axis) + std::copysign(reach, extreme);
      return Rejection{"waypoints",
                       "segment " + std::to_string(m) + " (waypoints " + std::to_string(m) + " to " +
                           std::to_string(m + 1) + ") leaves the geofence between them: " + kAxis[axis] + " reaches " +
                           format(bound) + " m, the fence is " + format(config.geofence_min_W(axis)) + " .. " +
                           format(config.geofence_max_W(axis)) + " m"};
    }
  }
  return std::nullopt;
}
}  // namespace mavstack::trajectory
