#pragma once

#include <Eigen/Core>

namespace mavstack::allocation::detail {

// Sizes of the linear programs of saturated allocation: at most 8 rotor variables plus 8
// deviation variables (the last-resort stage) and at most 4 equality rows (the rows of A).
inline constexpr int kLpMaxVariables = 16;
inline constexpr int kLpMaxRows = 4;
using LpVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kLpMaxVariables, 1>;
using LpMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kLpMaxRows, kLpMaxVariables>;

// Feasibility tolerance on the equality rows, in the (normalized, order-1) units of the caller.
inline constexpr double kLpTolerance = 1e-9;

// minimize c^T x subject to E x = b and lo <= x <= hi (lo <= hi, all finite). Dense two-phase
// simplex with Bland's rule, so it terminates on the degenerate vertices that symmetric rotor
// layouts produce. No heap allocation. Returns false (leaving *x unspecified) if infeasible.
bool solve_bounded_lp(const LpMatrix& E, const LpVector& b, const LpVector& c, const LpVector& lo,
                      const LpVector& hi, LpVector* x);

}  // namespace mavstack::allocation::detail
