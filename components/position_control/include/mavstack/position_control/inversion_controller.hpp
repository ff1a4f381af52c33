#pragma once
// Inversion-based direct position control (Achtelik et al., IROS 2013, Sec. III-B): position,
// velocity and acceleration errors -> body rates and collective thrust. Pure C++/Eigen.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "mavstack/position_control/inversion_controller_config.hpp"
#include "mavstack/position_control/pole_placement.hpp"
#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::position_control {

/// The estimator's state as the outer loop needs it (Eq. 1).
struct ControllerState {
  std::uint64_t stamp_ns{0};                         // stamp of the IMU sample it belongs to
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};      // position (m)
  Eigen::Vector3d v_W{Eigen::Vector3d::Zero()};      // velocity (m/s)
  Eigen::Vector3d a_W{Eigen::Vector3d::Zero()};      // bias-corrected measured acceleration, gravity
                                                     // removed: R_WB f_B - g z_W (m/s^2)
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};  // body to world; normalized here
  bool valid{true};                                  // estimator says the state is usable
  bool stale{false};                                 // caller says the state is too old
};

/// A trajectory and the absolute time (ns, same clock as the state stamps) of its t = 0.
struct ActiveTrajectory {
  const trajectory::PiecewisePolynomial* polynomial{nullptr};  // not owned; null = none
  std::uint64_t start_ns{0};
};

/// Bits of PositionCommand::flags.
enum CommandFlag : std::uint32_t {
  kFallback = 1u << 0,        // safe command (level, hover thrust), see InversionController
  kThrustLimited = 1u << 1,   // T clamped to [thrust_min, thrust_max]
  kRateLimited = 1u << 2,     // w_cmd scaled or clamped to max_rate_xy / max_rate_z
  kNoTrajectory = 1u << 3,    // holding the hover setpoint
  kStateInvalid = 1u << 4,    // fallback cause: valid == false or a non-finite field
  kStateStale = 1u << 5,      // fallback cause: stale == true, stamp went back or jumped
  kOutputInvalid = 1u << 6,   // fallback cause: the law produced a non-finite value
};

/// Output of one outer-loop update; the rate loop's input.
struct PositionCommand {
  Eigen::Vector3d w_cmd_B{Eigen::Vector3d::Zero()};  // commanded body rates (rad/s)
  double thrust{0.0};                                // T: mass-normalized thrust along z_B (m/s^2)
  std::uint32_t flags{0};                            // CommandFlag bits
  // The reference this update flew (published for recordings). In a fallback: the last one, at rest.
  Eigen::Vector3d p_ref_W{Eigen::Vector3d::Zero()};  // m
  Eigen::Vector3d v_ref_W{Eigen::Vector3d::Zero()};  // m/s
  Eigen::Vector3d a_ref_W{Eigen::Vector3d::Zero()};  // m/s^2
  Eigen::Vector3d j_ref_W{Eigen::Vector3d::Zero()};  // m/s^3
  double yaw_ref{0.0};                               // rad
  double yaw_rate_ref{0.0};                          // rad/s
  bool has(CommandFlag f) const { return (flags & f) != 0u; }
};

/// Outer loop of Sec. III-B. Per axis, K from design_axis_gains() (Eq. 11), u = K (x_ref - x) +
/// [a_ref, j_ref] (Eq. 12); then T = z_B . (u_a + g z_W) (Eq. 13), w_x = -y_B . u_j / T,
/// w_y = x_B . u_j / T (Eq. 14), and w_z = yaw-rate feed-forward (Eq. 8 or its exact form, see
/// YawFeedforward) + P(I) on the yaw error (heading of x_B; the loop's only atan2).
///
/// Reference: with a trajectory, sampled at t = (state.stamp_ns - start_ns) * 1e-9 (before its
/// start it is its start point at rest, after its end its end point at rest). Without one, the
/// hover setpoint: set by set_hover_setpoint(), else latched on the first valid update without a
/// trajectory: to the last reference if the previous update flew one (so a cancelled or finished
/// trajectory holds where its reference was), otherwise to the measured position and yaw. Flying
/// a trajectory clears the latch.
///
/// Fallback (flag kFallback plus the cause): if the state is invalid, stale, non-finite, its
/// stamp went back or advanced more than max_state_gap_s since the previous update, or the law
/// gives a non-finite value: w_x, w_y = fallback_level_gain * (roll/pitch toward level) if the
/// attitude is finite, else 0; w_z = 0; T = g. Filter and yaw integral restart at the next
/// good update, which is measured from the rejected stamp (one bad stamp costs one update).
/// update() never throws and never returns a non-finite value.
///
/// Measured acceleration: low-pass filtered (first order, accel_filter_cutoff_hz) on the state
/// stamps; it enters only u_j (design_axis_gains), so the thrust path has no algebraic loop.
class InversionController {
 public:
  /// @throws std::invalid_argument if the config is invalid (see validate()).
  explicit InversionController(const InversionControllerConfig& config);

  PositionCommand update(const ControllerState& state, const ActiveTrajectory& trajectory);

  /// Hover here (position in W, m; yaw in rad) whenever no trajectory is given.
  void set_hover_setpoint(const Eigen::Vector3d& p_W, double yaw);
  /// Forgets filter, yaw integral, last stamp and hover setpoint (e.g. on re-arming).
  void reset();

  const AxisGains& gains(int axis) const { return gains_[axis]; }  // axis 0, 1, 2 = x, y, z
  bool has_hover_setpoint() const { return hover_set_; }
  const Eigen::Vector3d& hover_position_W() const { return hover_p_W_; }
  double hover_yaw() const { return hover_yaw_; }

 private:
  PositionCommand fallback(const ControllerState& state, std::uint32_t cause);

  InversionControllerConfig config_;
  AxisGains gains_[3];
  // Per-axis columns of K, gathered for vector arithmetic in W.
  Eigen::Vector3d ka_p_, ka_v_, kj_p_, kj_v_, kj_a_;
  double filter_tau_s_{0.0};  // 1 / (2 pi f_c); 0 = no filter

  bool have_stamp_{false};
  std::uint64_t last_stamp_ns_{0};
  bool filter_ready_{false};
  Eigen::Vector3d a_filtered_W_{Eigen::Vector3d::Zero()};
  double yaw_integral_{0.0};  // rad s
  bool hover_set_{false};
  Eigen::Vector3d hover_p_W_{Eigen::Vector3d::Zero()};
  double hover_yaw_{0.0};
  bool last_had_trajectory_{false};
  Eigen::Vector3d last_p_ref_W_{Eigen::Vector3d::Zero()};
  double last_yaw_ref_{0.0};
};

/// Roll/pitch rates (rad/s, B) that turn z_B toward z_W: gain * (e_z x R_WB^T e_z); w_z = 0.
Eigen::Vector3d level_rates_B(const Eigen::Matrix3d& R_WB, double gain);

}  // namespace mavstack::position_control
