#pragma once
// Gain design for the per-axis outer loop of Sec. III-B (Eqs. 9-12) from closed-loop poles.
#include <Eigen/Core>

namespace mavstack::position_control {

/// K of Eq. (11) for one axis: rows u_a, u_j (pseudo-controls, m/s^2 and m/s^3); columns the
/// errors of p, v, a. u_err = K (x_ref - x).
using AxisGains = Eigen::Matrix<double, 2, 3>;

/// Designs K so that the axis has exactly the closed-loop poles {l1, l2, l3} (rad/s, real, < 0).
///
/// Model. The notes' form of Eqs. (9)-(10), dv/dt = a + u_a, counts the acceleration twice: the
/// state a is the measured acceleration, which already is what the thrust realizes. Linearized
/// at hover (z_B = z_W), Eqs. (2), (3), (13), (14) give instead, per axis:
///   along z_B (the z axis): a = u_a, realized at once by the thrust (Eq. 13); order 2;
///   across z_B (x and y):   da/dt = u_j, realized by tilting (Eq. 14: the rates turn exactly the
///                           part of u_j normal to z_B into jerk); a is a state, order 3:
///                           dx/dt = A x + b_j u_j, A = [[0 1 0],[0 0 1],[0 0 0]], b_j = [0 0 1]^T.
/// Design. u_a = a_ref + kp e_p + kv e_v, and u_j = d(u_a)/dt + ka (u_a - a), i.e. the jerk that
/// keeps a on u_a plus a first-order pull toward it:
///   K = [[kp,       kv,            0      ],
///        [ka kp,    kp + ka kv,    kv + ka]],
///   kp = l1 l2, kv = -(l1 + l2), ka = -l3.
/// Across z_B the closed loop A - b_j K_j has s^3 + (kv+ka) s^2 + (kp+ka kv) s + ka kp
/// = (s + ka)(s^2 + kv s + kp): poles exactly {l1, l2, l3}. Along z_B, s^2 + kv s + kp: {l1, l2},
/// and the l3 mode is the (instant) thrust. Either way the position error obeys the same {l1, l2}
/// and the acceleration error u_a - a decays with l3, in whatever direction z_B points.
/// @throws std::invalid_argument unless all poles are finite and < 0 and l3 is the fastest
/// (the acceleration must settle before the position: |l3| >= |l1|, |l2|).
AxisGains design_axis_gains(const Eigen::Vector3d& poles);

}  // namespace mavstack::position_control
