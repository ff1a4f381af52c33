#pragma once
// Minimum-derivative piecewise polynomials with fixed segment durations (Sec. IV, Eqs. 22-25).
// Pure C++/Eigen.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::trajectory {
/// The derivative o whose squared integral Eq. (23) minimizes.
enum class Objective { kVelocity = 1, kAcceleration = 2, kJerk = 3, kSnap = 4 };

std::string_view objective_name(Objective objective);  // "velocity", ..., "snap"

constexpr int kContinuousDerivatives = 4;  // derivatives 0..4 continuous at joints (Eq. 25)
constexpr int kJointValues = kContinuousDerivatives + 1;
constexpr int kAxes = 4;                   // x, y, z, yaw
constexpr int kMinDegree = 6;
constexpr int kMaxDegree = 12;

/// Eq. (24) at one waypoint for one axis: value[0] is the position (always imposed), value[i]
/// (i = 1..4) the i-th derivative, imposed where fixed[i]; a free derivative is only continuous.
struct JointConstraint {
  std::array<double, kJointValues> value{};
  std::array<bool, kJointValues> fixed{{true, false, false, false, false}};
};

/// One fixed-times problem: M + 1 waypoints, M durations, all four axes.
struct PlanProblem {
  std::vector<std::array<JointConstraint, kAxes>> waypoints;  // [k][axis], axes x, y, z, yaw
  std::vector<double> durations_s;                            // T_m, size M
};

/// The first and last waypoint at rest (derivatives 1..4 fixed to 0), intermediate ones position
/// only: the default constraints of Sec. IV. positions are columns x, y, z, yaw.
PlanProblem rest_to_rest_problem(const std::vector<Eigen::Vector4d>& positions, std::vector<double> durations_s);

/// Smallest degree for which the default constraints leave a unique optimum: M segments carry
/// M (D + 1) coefficients against 5 + 5 end and 6 (M - 1) joint constraints, so D + 1 >= 6 + 4 / M:
/// D >= 9 for 2 waypoints, 7 for 3 or 4, 6 for 5 or more.
int minimum_degree(std::size_t waypoint_count);

struct PlanResult {
  PiecewisePolynomial trajectory;
  double cost{0.0};  // Eq. (23) summed over x, y, z, yaw and segments, no factor 1/2
  double min_pivot_ratio{1.0};  // min over block LU factors of min|u_ii| / max|u_ii| (equilibrated; diagnostic)
};

/// Closed-form solver of Eqs. (22)-(25). Each segment is solved on the unit interval (time scaled
/// by T_m), its free coefficients eliminated in closed form, which leaves a block-tridiagonal system
/// in the free joint derivatives (plus, for D < 9, the multipliers of the segment's own consistency
/// constraints); block elimination makes plan() O(M).
class PolynomialPlanner {
 public:
  /// @throws std::invalid_argument unless kMinDegree <= degree <= kMaxDegree.
  PolynomialPlanner(int degree, Objective objective);

  int degree() const { return degree_; }
  Objective objective() const { return objective_; }

  /// @throws std::invalid_argument for fewer than 2 waypoints, a duration count other than M, a
  /// non-positive or non-finite duration or value, or a degree below minimum_degree();
  /// std::runtime_error if the fixed derivatives leave no (unique) solution at this degree.
  PlanResult plan(const PlanProblem& problem) const;

  /// Eq. (23) of one segment's physical coefficients (lowest power first) over [0, T].
  double segment_cost(const Eigen::Ref<const Eigen::VectorXd>& coefficients, double duration_s) const;

 private:
  int degree_;
  Objective objective_;
  int q_;                    // consistency constraints per segment, max(0, 9 - D)
  Eigen::MatrixXd coeffs_;   // G: unit-interval coefficients a = G e from the 10 end values e
  Eigen::MatrixXd hessian_;  // H = G^T Q G (+ rho W W^T for D < 9): segment cost in e
  Eigen::MatrixXd consistency_;  // W^T (q x 10): e is reachable by degree D iff W^T e = 0
};
}  // namespace mavstack::trajectory
