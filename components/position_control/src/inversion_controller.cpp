#include "mavstack/position_control/inversion_controller.hpp"

#include <algorithm>
#include <cmath>

namespace mavstack::position_control {
namespace {
constexpr double kPi = 3.14159265358979323846;
// Below this |y_B . y_C| (about 78 deg of roll relative to the yaw frame) the exact yaw
// feed-forward divides by ~0; Eq. (8) is used instead.
constexpr double kMinExactYawDenominator = 0.2;

// A quaternion we can turn into a rotation: finite and not far from unit length.
bool usable(const Eigen::Quaterniond& q) {
  const double n2 = q.coeffs().squaredNorm();
  return std::isfinite(n2) && n2 > 0.25 && n2 < 4.0;
}

double signed_seconds(std::uint64_t later_ns, std::uint64_t earlier_ns) {
  return later_ns >= earlier_ns ? static_cast<double>(later_ns - earlier_ns) * 1e-9
                                : -static_cast<double>(earlier_ns - later_ns) * 1e-9;
}

Eigen::Vector3d limit_rates(Eigen::Vector3d w, double max_xy, double max_z, bool* limited) {
  const double n2 = w.x() * w.x() + w.y() * w.y();
  if (n2 > max_xy * max_xy) {
    // Scale roll and pitch together: keeps the direction of the requested tilt.
    const double s = max_xy / std::sqrt(n2);
    w.x() *= s;
    w.y() *= s;
    *limited = true;
  }
  if (std::abs(w.z()) > max_z) {
    w.z() = std::copysign(max_z, w.z());
    *limited = true;
  }
  return w;
}
}  // namespace

Eigen::Vector3d level_rates_B(const Eigen::Matrix3d& R_WB, double gain) {
  // z_W seen from B; rotating about e_z x z_W_B turns z_B toward z_W. Its z component is 0.
  const Eigen::Vector3d z_W_B = R_WB.row(2).transpose();
  return gain * Eigen::Vector3d(-z_W_B.y(), z_W_B.x(), 0.0);
}

InversionController::InversionController(const InversionControllerConfig& config) : config_(config) {
  validate(config_);
  gains_[0] = design_axis_gains(config_.poles_xy);
  gains_[1] = gains_[0];
  gains_[2] = design_axis_gains(config_.poles_z);
  for (int i = 0; i < 3; ++i) {
    ka_p_[i] = gains_[i](0, 0);
    ka_v_[i] = gains_[i](0, 1);
    kj_p_[i] = gains_[i](1, 0);
    kj_v_[i] = gains_[i](1, 1);
    kj_a_[i] = gains_[i](1, 2);
  }
  filter_tau_s_ = config_.accel_filter_cutoff_hz > 0.0 ? 1.0 / (2.0 * kPi * config_.accel_filter_cutoff_hz) : 0.0;
}

void InversionController::set_hover_setpoint(const Eigen::Vector3d& p_W, double yaw) {
  hover_p_W_ = p_W;
  hover_yaw_ = yaw;
  hover_set_ = p_W.allFinite() && std::isfinite(yaw);
}

void InversionController::reset() {
  have_stamp_ = false;
  filter_ready_ = false;
  yaw_integral_ = 0.0;
  hover_set_ = false;
  last_had_trajectory_ = false;
}

PositionCommand InversionController::fallback(const ControllerState& state, std::uint32_t cause) {
  filter_ready_ = false;
  yaw_integral_ = 0.0;
  PositionCommand c;
  c.flags = kFallback | cause;
  c.thrust = std::clamp(config_.gravity, config_.thrust_min, config_.thrust_max);
  if (usable(state.q_WB)) {
    bool limited = false;
    const Eigen::Vector3d w =
        level_rates_B(state.q_WB.normalized().toRotationMatrix(), config_.fallback_level_gain);
    c.w_cmd_B = limit_rates(w, config_.max_rate_xy, config_.max_rate_z, &limited);
    if (!c.w_cmd_B.allFinite()) c.w_cmd_B.setZero();
  }
  c.p_ref_W = last_p_ref_W_;
  c.yaw_ref = last_yaw_ref_;
  return c;
}

PositionCommand InversionController::update(const ControllerState& state, const ActiveTrajectory& trajectory) {
  // Time comes from the stamps only (lockstep simulation and flight alike).
  std::uint32_t cause = 0;
  double dt = 0.0;
  if (have_stamp_) {
    dt = signed_seconds(state.stamp_ns, last_stamp_ns_);
    if (dt < 0.0 || dt > config_.max_state_gap_s) cause |= kStateStale;
  }
  have_stamp_ = true;
  last_stamp_ns_ = state.stamp_ns;
  if (state.stale) cause |= kStateStale;
  if (!state.valid || !state.p_W.allFinite() || !state.v_W.allFinite() || !state.a_W.allFinite() ||
      !usable(state.q_WB)) {
    cause |= kStateInvalid;
  }
  if (cause != 0u) return fallback(state, cause);

  const Eigen::Matrix3d R = state.q_WB.normalized().toRotationMatrix();
  PositionCommand out;

  // Reference: the trajectory at this stamp, or the hover setpoint.
  Eigen::Vector3d p_ref, v_ref, a_ref, j_ref;
  double yaw_ref = 0.0;
  double yaw_rate_ref = 0.0;
  if (trajectory.polynomial != nullptr && !trajectory.polynomial->empty()) {
    const trajectory::FlatState f = trajectory.polynomial->sample(signed_seconds(state.stamp_ns, trajectory.start_ns));
    p_ref = f.p_W;
    v_ref = f.v_W;
    a_ref = f.a_W;
    j_ref = f.j_W;
    yaw_ref = f.yaw;
    yaw_rate_ref = f.yaw_rate;
    hover_set_ = false;
    last_had_trajectory_ = true;
  } else {
    if (!hover_set_) {
      if (last_had_trajectory_) {
        hover_p_W_ = last_p_ref_W_;
        hover_yaw_ = last_yaw_ref_;
      } else {
        hover_p_W_ = state.p_W;
        hover_yaw_ = std::atan2(R(1, 0), R(0, 0));  // once per latch, not per update
      }
      hover_set_ = true;
    }
    last_had_trajectory_ = false;
    p_ref = hover_p_W_;
    v_ref.setZero();
    a_ref.setZero();
    j_ref.setZero();
    yaw_ref = hover_yaw_;
    out.flags |= kNoTrajectory;
  }
  last_p_ref_W_ = p_ref;
  last_yaw_ref_ = yaw_ref;
  out.p_ref_W = p_ref;
  out.v_ref_W = v_ref;
  out.a_ref_W = a_ref;
  out.j_ref_W = j_ref;
  out.yaw_ref = yaw_ref;
  out.yaw_rate_ref = yaw_rate_ref;

  // Measured acceleration, first-order low-pass on the stamps (backward Euler: stable for any dt).
  Eigen::Vector3d a_fb = state.a_W;
  if (filter_tau_s_ > 0.0) {
    if (!filter_ready_) {
      a_filtered_W_ = state.a_W;
      filter_ready_ = true;
    } else {
      a_filtered_W_ += (dt / (filter_tau_s_ + dt)) * (state.a_W - a_filtered_W_);
    }
    a_fb = a_filtered_W_;
  }

  // (11)-(12) per axis, gains from design_axis_gains(): the acceleration error enters u_j only.
  const Eigen::Vector3d e_p = p_ref - state.p_W;
  const Eigen::Vector3d e_v = v_ref - state.v_W;
  const Eigen::Vector3d e_a = a_ref - a_fb;
  const Eigen::Vector3d u_a = a_ref + ka_p_.cwiseProduct(e_p) + ka_v_.cwiseProduct(e_v);
  const Eigen::Vector3d u_j =
      j_ref + kj_p_.cwiseProduct(e_p) + kj_v_.cwiseProduct(e_v) + kj_a_.cwiseProduct(e_a);

  const auto x_B = R.col(0);
  const auto y_B = R.col(1);
  const auto z_B = R.col(2);

  // (13): thrust along z_B realizing u_a plus gravity compensation. The clamp keeps T >= t_min > 0.
  double T = z_B.dot(u_a) + config_.gravity * z_B.z();
  if (!(T >= config_.thrust_min)) {  // also catches NaN; a NaN u_a is caught by the final check
    T = config_.thrust_min;
    out.flags |= kThrustLimited;
  } else if (T > config_.thrust_max) {
    T = config_.thrust_max;
    out.flags |= kThrustLimited;
  }

  // (14): w_x, w_y from the jerk pseudo-control; T >= t_min holds here, so no division by 0.
  Eigen::Vector3d w;
  w.x() = -y_B.dot(u_j) / T;
  w.y() = x_B.dot(u_j) / T;

  // Yaw error between the heading of x_B and yaw_ref, wrapped to (-pi, pi]: the only atan2.
  const double c = std::cos(yaw_ref);
  const double s = std::sin(yaw_ref);
  double e_yaw = std::atan2(R(0, 0) * s - R(1, 0) * c, R(0, 0) * c + R(1, 0) * s);
  if (e_yaw <= -kPi) e_yaw = kPi;

  // Yaw-rate feed-forward. Exact: differentiate x_B . y_C(psi) = 0 (yaw = heading of x_B), with
  // dx_B/dt = w_z y_B - w_y z_B and dy_C/dt = -dpsi x_C. Eq. (8) is its small-tilt form.
  double w_z_ff = yaw_rate_ref * z_B.z();  // (8)
  if (config_.yaw_feedforward == YawFeedforward::kExact) {
    const double den = c * R(1, 1) - s * R(0, 1);  // y_B . y_C
    if (std::abs(den) > kMinExactYawDenominator) {
      w_z_ff = (yaw_rate_ref * (c * R(0, 0) + s * R(1, 0)) + w.y() * (c * R(1, 2) - s * R(0, 2))) / den;
    }
  }
  double w_z = w_z_ff + config_.yaw_kp * e_yaw;
  if (config_.yaw_ki > 0.0) {
    // Anti-windup: stop integrating while w_z saturates in the error's direction; bound the term.
    const double trial = w_z + config_.yaw_ki * yaw_integral_;
    if (std::abs(trial) < config_.max_rate_z || (trial > 0.0) != (e_yaw > 0.0)) yaw_integral_ += e_yaw * dt;
    const double i_max = config_.yaw_integral_max / config_.yaw_ki;
    yaw_integral_ = std::clamp(yaw_integral_, -i_max, i_max);
    w_z += config_.yaw_ki * yaw_integral_;
  }
  w.z() = w_z;

  bool limited = false;
  out.w_cmd_B = limit_rates(w, config_.max_rate_xy, config_.max_rate_z, &limited);
  if (limited) out.flags |= kRateLimited;
  out.thrust = T;

  if (!out.w_cmd_B.allFinite() || !std::isfinite(out.thrust) || !u_a.allFinite()) {
    return fallback(state, kOutputInvalid);
  }
  return out;
}

}  // namespace mavstack::position_control
