#pragma once
// 6-DOF rigid body kinematics/dynamics and the RK4 step the plant integrates it with.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mavstack::sim {

/// Rigid body state; the body origin is the centre of mass.
struct RigidBodyState {
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};             // position (m), world W (z up)
  Eigen::Vector3d v_W{Eigen::Vector3d::Zero()};             // velocity (m/s), W
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};  // attitude, maps B to W; unit
  Eigen::Vector3d w_B{Eigen::Vector3d::Zero()};             // angular rate (rad/s), body B
};

/// Time derivative of RigidBodyState; q_dot holds the quaternion coefficients (x, y, z, w).
struct RigidBodyRate {
  Eigen::Vector3d p_dot_W;
  Eigen::Vector3d v_dot_W;  // acceleration a_W (m/s^2)
  Eigen::Vector4d q_dot;
  Eigen::Vector3d w_dot_B;  // angular acceleration (rad/s^2), B
};

/// x + h * rate, quaternion coefficients added without normalization (RK4 stage values).
inline RigidBodyState advanced(const RigidBodyState& x, const RigidBodyRate& rate, double h) {
  RigidBodyState y;
  y.p_W = x.p_W + h * rate.p_dot_W;
  y.v_W = x.v_W + h * rate.v_dot_W;
  y.q_WB.coeffs() = x.q_WB.coeffs() + h * rate.q_dot;
  y.w_B = x.w_B + h * rate.w_dot_B;
  return y;
}

/// Newton-Euler: dv/dt = force_W / m, I dw/dt = torque_B - w x I w, dq/dt = q * (0, w) / 2.
/// force_W includes gravity. `q` need not be unit (RK4 stages): dq/dt is linear in q, which keeps
/// the field smooth around the unit sphere so RK4 keeps its order.
inline RigidBodyRate rigid_body_rate(const RigidBodyState& x, const Eigen::Vector3d& force_W,
                                     const Eigen::Vector3d& torque_B, double mass_kg,
                                     const Eigen::Matrix3d& inertia_B,
                                     const Eigen::Matrix3d& inertia_inverse_B) {
  RigidBodyRate rate;
  rate.p_dot_W = x.v_W;
  rate.v_dot_W = force_W / mass_kg;
  const Eigen::Quaterniond w_quat(0.0, x.w_B.x(), x.w_B.y(), x.w_B.z());
  rate.q_dot = 0.5 * (x.q_WB * w_quat).coeffs();
  rate.w_dot_B = inertia_inverse_B * (torque_B - x.w_B.cross(inertia_B * x.w_B));
  return rate;
}

/// One classical RK4 step of length h. `f(tau, x)` returns the RigidBodyRate at time
/// t0 + tau; it is called with tau = 0, h/2, h/2, h exactly (callers may key on those values).
/// The quaternion is normalized once at the end.
template <class RateFunction>
RigidBodyState rk4_step(const RigidBodyState& x, double h, RateFunction&& f) {
  const double half = 0.5 * h;
  const RigidBodyRate k1 = f(0.0, x);
  const RigidBodyRate k2 = f(half, advanced(x, k1, half));
  const RigidBodyRate k3 = f(half, advanced(x, k2, half));
  const RigidBodyRate k4 = f(h, advanced(x, k3, h));
  const double sixth = h / 6.0;
  RigidBodyState y;
  y.p_W = x.p_W + sixth * (k1.p_dot_W + 2.0 * (k2.p_dot_W + k3.p_dot_W) + k4.p_dot_W);
  y.v_W = x.v_W + sixth * (k1.v_dot_W + 2.0 * (k2.v_dot_W + k3.v_dot_W) + k4.v_dot_W);
  y.q_WB.coeffs() = x.q_WB.coeffs() + sixth * (k1.q_dot + 2.0 * (k2.q_dot + k3.q_dot) + k4.q_dot);
  y.q_WB.normalize();
  y.w_B = x.w_B + sixth * (k1.w_dot_B + 2.0 * (k2.w_dot_B + k3.w_dot_B) + k4.w_dot_B);
  return y;
}

}  // namespace mavstack::sim
