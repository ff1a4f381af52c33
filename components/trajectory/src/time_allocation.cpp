#include "mavstack/trajectory/time_allocation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "mavstack/trajectory/segment_extrema.hpp"

namespace mavstack::trajectory {
namespace {
using Peaks = std::vector<std::array<double, 4>>;

Peaks peaks_of(const PiecewisePolynomial& trajectory, const std::array<bool, 4>& wanted, double rel_tol) {
  Peaks out(trajectory.segment_count(), std::array<double, 4>{{0.0, 0.0, 0.0, 0.0}});
  for (std::size_t m = 0; m < trajectory.segment_count(); ++m) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int n = 1; n <= 4; ++n) {
        if (!wanted[static_cast<std::size_t>(n - 1)]) continue;
        double& p = out[m][static_cast<std::size_t>(n - 1)];
        p = std::max(p, max_abs_derivative(trajectory.segments()[m], axis, n, rel_tol));
      }
    }
  }
  return out;
}

struct Iterate {
  std::vector<double> durations;
  PlanResult plan;
  std::vector<double> ratio;  // per segment max_n c(n)^(1/n), Eqs. (26)-(27)
  double total{0.0};
};
}  // namespace

bool DerivativeLimits::any() const {
  return std::any_of(max.begin(), max.end(), [](double v) { return std::isfinite(v) && v > 0.0; });
}

std::vector<std::array<double, 4>> segment_peaks(const PiecewisePolynomial& trajectory, double rel_tol) {
  return peaks_of(trajectory, {{true, true, true, true}}, rel_tol);
}

PlanResult allocate_times(const PolynomialPlanner& planner, PlanProblem problem, const DerivativeLimits& limits,
                          const TimeAllocationOptions& options, TimeAllocationReport* report) {
  if (!limits.any()) throw std::invalid_argument("time allocation needs at least one finite limit > 0");
  std::array<bool, 4> wanted{};
  for (int n = 0; n < 4; ++n) {
    const double l = limits.max[static_cast<std::size_t>(n)];
    if (!(l > 0.0)) throw std::invalid_argument("limits must be > 0");
    wanted[static_cast<std::size_t>(n)] = std::isfinite(l);
  }
  const std::size_t joints = problem.waypoints.size();
  if (joints < 2) throw std::invalid_argument("need at least 2 waypoints, got " + std::to_string(joints));
  const std::size_t segments = joints - 1;
  // Rest-to-rest (all fixed derivatives zero): stretching all durations by s is exactly the same
  // trajectory in time t / s, so the global rescale needs no re-solve.
  bool homogeneous = true;
  for (const auto& wp : problem.waypoints) {
    for (int axis = 0; axis < kAxes; ++axis) {
      for (int i = 1; i < kJointValues; ++i) {
        const JointConstraint& c = wp[static_cast<std::size_t>(axis)];
        if (c.fixed[static_cast<std::size_t>(i)] && c.value[static_cast<std::size_t>(i)] != 0.0) homogeneous = false;
      }
    }
  }
  std::vector<double> initial(segments);
  for (std::size_t m = 0; m < segments; ++m) {
    double length = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      length += std::pow(problem.waypoints[m + 1][static_cast<std::size_t>(axis)].value[0] -
                             problem.waypoints[m][static_cast<std::size_t>(axis)].value[0], 2);
    }
    length = std::sqrt(length);
    if (!(length > 0.0)) {
      throw std::invalid_argument("waypoints " + std::to_string(m) + " and " + std::to_string(m + 1) + " coincide");
    }
    double t = 0.0;
    for (int n = 1; n <= 4; ++n) {
      if (wanted[static_cast<std::size_t>(n - 1)]) t = std::max(t, std::pow(length / limits.max[static_cast<std::size_t>(n - 1)], 1.0 / n));
    }
    initial[m] = t;
  }

  const int o = static_cast<int>(planner.objective());
  int solves = 0;
  const auto evaluate = [&](const std::vector<double>& durations) {
    Iterate it;
    it.durations = durations;
    problem.durations_s = durations;
    it.plan = planner.plan(problem);
    ++solves;
    const Peaks p = peaks_of(it.plan.trajectory, wanted, options.extrema_tol);
    it.ratio.assign(segments, 0.0);
    for (std::size_t m = 0; m < segments; ++m) {
      // Eq. (26) c(n) = peak / limit; the factor that makes it 1 is c(n)^(1/n) (Eq. 27). We take the
      // n with the largest factor (not the largest c(n)) so that no other derivative stays above its limit.
      for (int n = 1; n <= 4; ++n) {
        if (!wanted[static_cast<std::size_t>(n - 1)]) continue;
        const double c = p[m][static_cast<std::size_t>(n - 1)] / limits.max[static_cast<std::size_t>(n - 1)];
        it.ratio[m] = std::max(it.ratio[m], std::pow(c, 1.0 / n));
      }
    }
    it.total = std::accumulate(durations.begin(), durations.end(), 0.0);
    return it;
  };
  // Global rescale so that the tightest limit anywhere is met exactly.
  const auto make_feasible = [&](const std::vector<double>& durations) {
    Iterate it = evaluate(durations);
    double g = *std::max_element(it.ratio.begin(), it.ratio.end());
    if (homogeneous) {
      std::vector<Segment> segs = it.plan.trajectory.segments();
      for (std::size_t m = 0; m < segments; ++m) {
        segs[m].duration_s *= g;
        it.durations[m] = segs[m].duration_s;
        double s = 1.0;
        for (Eigen::Index k = 0; k < segs[m].coefficients.cols(); ++k, s /= g) segs[m].coefficients.col(k) *= s;
        it.ratio[m] /= g;
      }
      it.plan.trajectory = PiecewisePolynomial(std::move(segs));
      it.plan.cost *= std::pow(g, 1 - 2 * o);
      it.total *= g;
      return it;
    }
    for (int k = 0; k < 30 && g > 1.0; ++k) {
      std::vector<double> stretched = it.durations;
      for (double& t : stretched) t *= g * (1.0 + 1e-9 * k);
      it = evaluate(stretched);
      g = *std::max_element(it.ratio.begin(), it.ratio.end());
    }
    if (g > 1.0) throw std::runtime_error("time allocation: the fixed derivatives violate the limits");
    return it;
  };

  // Literal Eq. (27) iterate `current` (possibly infeasible), each one also rescaled globally into a
  // feasible candidate; the shortest candidate is kept. A step that increases the worst mismatch
  // max_m |log r_m| (divergence) halves alpha and restarts from the best candidate.
  const auto mismatch = [](const Iterate& it) {
    double worst = 0.0;
    for (double r : it.ratio) worst = std::max(worst, std::abs(std::log(r)));
    return worst;
  };
  Iterate current = evaluate(initial);
  Iterate best = make_feasible(current.durations);
  double alpha = 1.0;
  int iterations = 0;
  bool converged = false;
  int stalled = 0;  // iterations without a better candidate
  for (; iterations < options.max_iterations && stalled < 12; ++iterations) {
    if (*std::min_element(best.ratio.begin(), best.ratio.end()) >= 1.0 - options.tightness_tol) {
      converged = true;
      break;
    }
    std::vector<double> next(segments);
    for (std::size_t m = 0; m < segments; ++m) next[m] = current.durations[m] * std::pow(current.ratio[m], alpha);
    Iterate stepped = evaluate(next);
    Iterate candidate = make_feasible(stepped.durations);
    if (candidate.total < best.total * (1.0 - 1e-6)) {
      best = std::move(candidate);
      stalled = 0;
    } else {
      ++stalled;
    }
    if (mismatch(stepped) > mismatch(current)) {
      // Lengthening an overshooting segment made it worse (the divergent case): smaller steps.
      alpha *= 0.5;
      if (alpha < 1.0 / 1024.0) break;
      current = best;
    } else {
      current = std::move(stepped);
    }
  }
  if (report) {
    report->iterations = iterations;
    report->solves = solves;
    report->total_time_s = best.total;
    report->min_tightness = *std::min_element(best.ratio.begin(), best.ratio.end());
    report->converged = converged;
  }
  return std::move(best.plan);
}
}  // namespace mavstack::trajectory
