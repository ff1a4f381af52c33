#pragma once
// Segment durations from derivative limits (Sec. IV, Eqs. 26-27). Pure C++/Eigen.
#include <array>
#include <limits>
#include <vector>

#include "mavstack/trajectory/polynomial_planner.hpp"

namespace mavstack::trajectory {
/// Per-axis limits on |d^n p / dt^n| of x, y and z (yaw is not limited), n = 1..4:
/// velocity (m/s), acceleration (m/s^2), jerk (m/s^3), snap (m/s^4). Infinity: not limited.
struct DerivativeLimits {
  std::array<double, 4> max{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}};
  bool any() const;
};

struct TimeAllocationOptions {
  int max_iterations{100};    // re-solves of Eq. (27) steps, each followed by a global rescale
  double tightness_tol{1e-3};  // stop when every segment's tightest limit is within this ratio of 1
  double extrema_tol{1e-6};    // relative tolerance of the certified derivative bounds
};

struct TimeAllocationReport {
  int iterations{0};
  int solves{0};
  double total_time_s{0.0};
  double min_tightness{0.0};  // min over segments of max_n c(n)^(1/n): 1 = every segment at a limit
  bool converged{false};      // every segment within tightness_tol (else the best feasible iterate)
};

/// Largest |d^n/dt^n| of x, y, z on each segment (rows: segments, columns n = 1..4), certified bounds.
std::vector<std::array<double, 4>> segment_peaks(const PiecewisePolynomial& trajectory, double rel_tol = 1e-6);

/// Plans the problem with durations from Eqs. (26)-(27) (problem.durations_s is ignored). Starts from
/// T_m = max_n (L_m / limit_n)^(1/n) (L_m / v_max with only a speed limit) and iterates the
/// per-segment step of Eq. (27), T_m <- T_m (max_n c_m(n)^(1/n))^alpha, synchronized over x, y, z.
/// Every iterate is also rescaled globally by max_m max_n c_m(n)^(1/n) (exact for rest-to-rest
/// problems, since stretching time by s scales derivative n by s^-n; re-solved otherwise), which
/// meets the tightest limit exactly; the shortest such feasible candidate is returned. A step that
/// increases max_m |log(ratio_m)| halves alpha and restarts from the best candidate, so the result is
/// feasible and the loop ends even on paths where the literal iteration (alpha = 1) diverges.
/// @throws std::invalid_argument if no limit is finite and positive or two waypoints coincide;
/// whatever PolynomialPlanner::plan throws.
PlanResult allocate_times(const PolynomialPlanner& planner, PlanProblem problem, const DerivativeLimits& limits,
                          const TimeAllocationOptions& options = {}, TimeAllocationReport* report = nullptr);
}  // namespace mavstack::trajectory
