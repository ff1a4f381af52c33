#pragma once
// Extrema of a polynomial's derivatives over one segment, for the limits of Eq. (26). Pure C++.

namespace mavstack::trajectory {
/// Certified bound on max over t in [0, T] of |d^n/dt^n sum_k c[k] t^k| (local time, c lowest power
/// first): the result U satisfies max <= U <= (1 + rel_tol) max (+ 1e-300). The derivative is written
/// in the Bernstein basis on [0, 1], whose coefficients bound it (convex hull property); intervals
/// are halved by de Casteljau until each one's bound is within rel_tol of the largest value seen at
/// interval ends and at a start-up grid. Unlike sampling it cannot miss a narrow peak.
/// Preconditions: count <= 13, 0 <= n, T > 0.
double max_abs_derivative(const double* c, int count, double duration_s, int n, double rel_tol = 1e-6);

struct Segment;
/// The same bound for one axis (0..3) of a trajectory segment, of p - offset (offset shifts the value
/// only, n = 0: the distance from a point, e.g. a geofence's centre).
double max_abs_derivative(const Segment& segment, int axis, int n, double rel_tol = 1e-6, double offset = 0.0);
}  // namespace mavstack::trajectory
