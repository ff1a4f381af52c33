// libFuzzer harness: trajectory requests (validate_request, plan_trajectory). Bytes decode to a request and a
// geofence (trajectory_input.hpp); a bad request must end in a Rejection. An accepted one must be what the
// planner promises: M segments of the requested degree, finite, through every waypoint (so inside the
// geofence there), derivatives 0..4 continuous at joints (Eq. 25), fixed derivatives as given (rest at the
// ends unless given), and with time allocation every segment within the limits (Eq. 26).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "mavstack/trajectory/time_allocation.hpp"
#include "trajectory_input.hpp"

namespace {
using namespace mavstack::trajectory;

constexpr double kRelTol = 1e-6;  // of the magnitude of the terms that sum to a value
constexpr double kAbsTol = 1e-12;  // m, m/s^n: below any physical meaning (subnormal inputs have no relative one)

// Derivatives 0..4 of row `axis` of a segment at local time t, and for each the sum of the magnitudes of its
// terms (the scale its rounding error is relative to).
void derivatives_at(const Segment& s, int axis, double t, double* value, double* scale) {
  const int count = static_cast<int>(s.coefficients.cols());
  Eigen::VectorXd c = s.coefficients.row(axis).transpose();
  evaluate_derivatives(c.data(), count, t, value, kJointValues);
  Eigen::VectorXd a = c.cwiseAbs();
  evaluate_derivatives(a.data(), count, t, scale, kJointValues);
}

bool close(double a, double b, double scale) { return std::abs(a - b) <= kRelTol * scale + kAbsTol; }

void check_plan(const TrajectoryRequest& request, const TrajectoryServiceConfig& config, const PlannedTrajectory& plan) {
  const auto& segs = plan.trajectory.segments();
  const std::size_t m_count = request.waypoints.size() - 1;
  MAVSTACK_FUZZ_CHECK(segs.size() == m_count, "%zu segments for %zu waypoints", segs.size(), m_count + 1);
  MAVSTACK_FUZZ_CHECK(plan.degree == request.degree && plan.trajectory.degree() == request.degree, "degree %d",
                      plan.trajectory.degree());
  MAVSTACK_FUZZ_CHECK(std::isfinite(plan.cost), "cost %g", plan.cost);
  const std::vector<double> yaw = unwrapped_yaw(request.waypoints);
  for (std::size_t m = 0; m < m_count; ++m) {
    const Segment& s = segs[m];
    MAVSTACK_FUZZ_CHECK(std::isfinite(s.duration_s) && s.duration_s > 0.0, "segment %zu: T = %g", m, s.duration_s);
    MAVSTACK_FUZZ_CHECK(s.coefficients.allFinite(), "segment %zu: non-finite coefficients", m);
    if (!request.segment_times_s.empty()) {
      MAVSTACK_FUZZ_CHECK(s.duration_s == request.segment_times_s[m], "segment %zu: T = %g, asked %g", m, s.duration_s,
                          request.segment_times_s[m]);
    }
  }
  for (std::size_t k = 0; k <= m_count; ++k) {
    const WaypointRequest& w = request.waypoints[k];
    // The segment that ends here and the one that starts here (one of them at the ends).
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && k == 0) || (side == 1 && k == m_count)) continue;
      const Segment& s = segs[side == 0 ? k - 1 : k];
      const double t = side == 0 ? s.duration_s : 0.0;
      for (int axis = 0; axis < kAxes; ++axis) {
        double value[kJointValues], scale[kJointValues];
        derivatives_at(s, axis, t, value, scale);
        const double target = axis < 3 ? w.position_W(axis) : yaw[k];
        MAVSTACK_FUZZ_CHECK(close(value[0], target, std::max(scale[0], std::abs(target))),
                            "waypoint %zu axis %d: position %.17g, asked %.17g", k, axis, value[0], target);
        if (axis < 3) {
          const double lo = config.geofence_min_W(axis), hi = config.geofence_max_W(axis);
          const double slack = kRelTol * scale[0] + kAbsTol;
          MAVSTACK_FUZZ_CHECK(value[0] >= lo - slack && value[0] <= hi + slack, "waypoint %zu axis %d outside the geofence",
                              k, axis);
        }
        const bool end = k == 0 || k == m_count;
        for (int n = 1; n < kJointValues; ++n) {
          const auto& d = w.derivatives_W[static_cast<std::size_t>(n - 1)];
          if (axis < 3 && d) {
            MAVSTACK_FUZZ_CHECK(close(value[n], (*d)(axis), std::max(scale[n], std::abs((*d)(axis)))),
                                "waypoint %zu axis %d derivative %d: %.17g, fixed at %.17g", k, axis, n, value[n], (*d)(axis));
          } else if (end) {
            MAVSTACK_FUZZ_CHECK(close(value[n], 0.0, scale[n]), "end %zu axis %d derivative %d: %.17g, not at rest", k,
                                axis, n, value[n]);
          }
        }
      }
    }
    if (k == 0 || k == m_count) continue;
    // Eq. (25): derivatives 0..4 continuous at the joint.
    const Segment& before = segs[k - 1];
    const Segment& after = segs[k];
    for (int axis = 0; axis < kAxes; ++axis) {
      double a[kJointValues], sa[kJointValues], b[kJointValues], sb[kJointValues];
      derivatives_at(before, axis, before.duration_s, a, sa);
      derivatives_at(after, axis, 0.0, b, sb);
      for (int n = 0; n < kJointValues; ++n) {
        MAVSTACK_FUZZ_CHECK(close(a[n], b[n], std::max(sa[n], sb[n])),
                            "joint %zu axis %d derivative %d: %.17g before, %.17g after (scales %g, %g)", k, axis, n,
                            a[n], b[n], sa[n], sb[n]);
      }
    }
  }
  if (request.segment_times_s.empty()) {
    // Time allocation: every segment within every limit (Eq. 26); peaks are certified upper bounds.
    const auto peaks = segment_peaks(plan.trajectory);
    for (std::size_t m = 0; m < m_count; ++m) {
      for (int n = 0; n < 4; ++n) {
        const double limit = request.limits.max[static_cast<std::size_t>(n)];
        MAVSTACK_FUZZ_CHECK(peaks[m][static_cast<std::size_t>(n)] <= limit * (1.0 + 1e-5),
                            "segment %zu derivative %d: peak %.17g over the limit %.17g", m, n + 1,
                            peaks[m][static_cast<std::size_t>(n)], limit);
      }
    }
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mavstack::fuzz::Input in(data, size);
  const mavstack::fuzz::TrajectoryCase c = mavstack::fuzz::decode_trajectory(in);
  // The service's geofence comes from its config, whose loader takes finite numbers only (infinity: none).
  if (c.config.geofence_min_W.hasNaN() || c.config.geofence_max_W.hasNaN()) return -1;
  const PlanOutcome outcome = plan_trajectory(c.request, c.config);
  MAVSTACK_FUZZ_CHECK(outcome.plan.has_value() != outcome.rejection.has_value(), "plan and rejection both %s",
                      outcome.plan ? "set" : "unset");
  if (outcome.rejection) {
    MAVSTACK_FUZZ_CHECK(!outcome.rejection->reason.empty(), "a rejection without a reason");
    return 0;
  }
  MAVSTACK_FUZZ_CHECK(!validate_request(c.request, c.config), "planned a request that does not validate");
  check_plan(c.request, c.config, *outcome.plan);
  return 0;
}
