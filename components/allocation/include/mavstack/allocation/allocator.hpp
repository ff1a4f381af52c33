#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "mavstack/allocation/geometry.hpp"

namespace mavstack::allocation {

using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;  // no heap
using AllocationMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors>;
using PseudoInverse = Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4>;

/// Bits of RotorCommand.attainable_axes (idl/mavstack/msg/control.idl).
enum AxisBit : unsigned {
  kAxisRoll = 1U << 0,
  kAxisPitch = 1U << 1,
  kAxisYaw = 1U << 2,
  kAxisThrust = 1U << 3,
};
inline constexpr unsigned kAllAxes = kAxisRoll | kAxisPitch | kAxisYaw | kAxisThrust;

/// Bits of AllocationResult::modified: the parts of a request given up to respect the rotor limits,
/// in priority order (yaw first, then roll and pitch together, thrust last).
enum ModifiedBit : unsigned {
  kModifiedYaw = 1U << 0,
  kModifiedRollPitch = 1U << 1,
  kModifiedThrust = 1U << 2,
};

/// What Eq. (17) needs besides the geometry.
struct AllocatorParameters {
  Eigen::Vector4d k;             // [k_wx, k_wy, k_wz, k_T] of Eq. 18 (n in rad/s), each > 0
  double rotor_speed_min_rad_s;  // n_min >= 0 (idle while armed)
  double rotor_speed_max_rad_s;  // n_max > n_min
  double hover_thrust_m_s2;      // T at hover (g), where attainability is analysed, > 0
};

/// Authority left around hover (roll, pitch, yaw = 0, T = hover thrust), per axis in u_i units
/// (rad/s^2, rad/s^2, rad/s^2, m/s^2): the range of that axis with the axes of higher priority
/// held at hover and those of lower priority free (thrust: roll = pitch = 0, yaw free; roll:
/// pitch = 0, T = hover, yaw free; pitch likewise; yaw: roll = pitch = 0, T = hover). An axis is
/// attainable if its hover value lies strictly inside its range. Empty ranges are NaN.
struct AttainableAtHover {
  unsigned axes = 0;  // AxisBit set
  Eigen::Vector4d min = Eigen::Vector4d::Zero();
  Eigen::Vector4d max = Eigen::Vector4d::Zero();
};

/// One allocation. Failed rotors have n = 0; all others lie in [n_min, n_max].
struct AllocationResult {
  RotorVector rotor_speeds_rad_s;    // n
  RotorVector rotor_speeds_squared;  // n^2 (rad^2/s^2)
  Eigen::Vector4d achieved;          // u_i of the commanded n: diag(k) A n^2 (Eq. 18)
  bool saturated = false;            // the request was modified (see `modified`)
  bool used_null_space = false;      // the minimum-norm n^2 left the limits; the null space of A
                                     // brought it back with u_i unchanged
  unsigned modified = 0;             // ModifiedBit set
  unsigned attainable_axes = 0;      // AxisBit set, of the current failure set
};

/// Control allocation, Eq. (17): n^2 = A^+ diag(k)^-1 u_i with u_i = [dw/dt_x, dw/dt_y,
/// dw/dt_z, T], A^+ the Moore-Penrose (minimum-norm) inverse of the columns of the working
/// rotors, computed once per failure set. When the minimum-norm n^2 leaves [n_min^2, n_max^2],
/// the null space of A is used first (u_i exact, the least-norm n^2 within the limits); if no n^2
/// within the limits gives u_i, the request is degraded by priority: yaw is moved to the nearest
/// attainable value, then roll and pitch are scaled together toward zero (direction kept), then
/// thrust is clamped to its attainable range, and the least-norm n^2 for that request is flown.
/// The saturated cases solve small linear programs and a bound-constrained least-norm problem.
class Allocator {
 public:
  /// @throws std::invalid_argument if the parameters are out of range or the geometry has no
  /// rotors, more than kMaxRotors or a non-finite A.
  Allocator(const Geometry& geometry, const AllocatorParameters& parameters);

  /// Rotor i (from 0) is lost if failed[i]: its column leaves A, A^+ and the attainability are
  /// recomputed. Not for the control loop's hot path (it factorizes). Every rotor may be failed
  /// (then all speeds are 0). @throws std::invalid_argument if failed.size() != rotor_count().
  void set_failed_rotors(const std::vector<bool>& failed);

  /// Eq. (17) with saturation handling. A non-finite request commands idle (n_min) on the working
  /// rotors, with saturated set and every modified bit. Never throws.
  AllocationResult allocate(const Eigen::Vector4d& u_i) const;

  /// Eq. (18) forward: diag(k) A n^2, all rotors (a failed rotor's n^2 is 0 in every result).
  Eigen::Vector4d request_from(const RotorVector& n_squared) const;

  int rotor_count() const { return static_cast<int>(a_.cols()); }
  const AllocationMatrix& allocation_matrix() const { return a_; }  // A, all rotors
  /// A^+ of the working rotors' columns, rotor_count() x 4, zero rows for failed rotors.
  const PseudoInverse& pseudo_inverse() const { return pinv_; }
  const std::vector<bool>& failed_rotors() const { return failed_; }
  const AttainableAtHover& attainable() const { return attainable_; }
  const AllocatorParameters& parameters() const { return parameters_; }

 private:
  // Below, x = n^2 / n_max^2 and v = diag(k)^-1 u_i / n_max^2: order-1 numbers for the LPs.
  using Active = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;
  bool find_point(unsigned rows, const Eigen::Vector4d& v, Active* x) const;
  bool row_range(int row, unsigned fixed_rows, const Eigen::Vector4d& v, double* lo,
                 double* hi) const;
  bool max_roll_pitch_scale(const Eigen::Vector4d& v, double* scale) const;
  Active closest_deviation(const Eigen::Vector4d& v) const;
  Active degrade(const Eigen::Vector4d& v, unsigned* modified) const;
  Active minimum_norm_within_limits(const Active& feasible, const Eigen::Vector4d& v) const;
  void analyse_attainability();

  AllocatorParameters parameters_;
  AllocationMatrix a_;
  double scale_;  // n_max^2
  double x_min_;  // n_min^2 / n_max^2
  std::vector<bool> failed_;
  int active_count_ = 0;
  std::array<int, kMaxRotors> active_{};  // indices of the working rotors
  AllocationMatrix a_active_;             // their columns of A
  Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4> pinv_active_;
  PseudoInverse pinv_;
  AttainableAtHover attainable_;
};

}  // namespace mavstack::allocation
