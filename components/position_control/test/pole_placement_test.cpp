#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "mavstack/position_control/inversion_controller.hpp"
#include "mavstack/position_control/pole_placement.hpp"

namespace mavstack::position_control {
namespace {
constexpr double kG = 9.81;
constexpr unsigned kSeed = 20131103;
constexpr double kDt = 1e-3;  // 1 kHz loop

// Eigenvalues sorted by real part; imaginary parts must vanish for real poles.
std::vector<double> real_eigenvalues(const Eigen::MatrixXd& m) {
  const Eigen::VectorXcd ev = m.eigenvalues();
  std::vector<double> out;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    EXPECT_NEAR(ev[i].imag(), 0.0, 1e-5) << "eigenvalue " << i;
    out.push_back(ev[i].real());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<double> sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// The jerk-driven axis (across z_B): x = [p v a], dx/dt = A x + b_j u_j with u_j = -K_j x.
Eigen::Matrix3d jerk_loop(const AxisGains& k) {
  Eigen::Matrix3d a_cl;
  a_cl << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  a_cl.row(2) -= k.row(1);
  return a_cl;
}

// The thrust-driven axis (along z_B): x = [p v], a = u_a = -K_a [p v].
Eigen::Matrix2d thrust_loop(const AxisGains& k) {
  Eigen::Matrix2d a_cl;
  a_cl << 0, 1, -k(0, 0), -k(0, 1);
  return a_cl;
}

// Rows of K follow from the three poles as documented: u_a from l1, l2; u_j adds ka = -l3.
TEST(DesignAxisGains, MatchesDocumentedFormula) {
  const AxisGains k = design_axis_gains(Eigen::Vector3d(-2.0, -3.0, -8.0));
  // kp = 6, kv = 5, ka = 8.
  EXPECT_DOUBLE_EQ(k(0, 0), 6.0);
  EXPECT_DOUBLE_EQ(k(0, 1), 5.0);
  EXPECT_DOUBLE_EQ(k(0, 2), 0.0);
  EXPECT_DOUBLE_EQ(k(1, 0), 48.0);
  EXPECT_DOUBLE_EQ(k(1, 1), 46.0);
  EXPECT_DOUBLE_EQ(k(1, 2), 13.0);
}

// Seeded random poles: the jerk loop has exactly {l1, l2, l3}, the thrust loop exactly {l1, l2}.
TEST(DesignAxisGains, ClosedLoopHasConfiguredPoles) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> slow(0.3, 5.0), fast_factor(1.0, 10.0);
  for (int i = 0; i < 200; ++i) {
    const double l1 = -slow(rng), l2 = -slow(rng);
    const double l3 = -std::max(-l1, -l2) * fast_factor(rng);
    const AxisGains k = design_axis_gains(Eigen::Vector3d(l1, l2, l3));
    const std::vector<double> jerk = real_eigenvalues(jerk_loop(k));
    const std::vector<double> want3 = sorted({l1, l2, l3});
    // Repeated poles are ill-conditioned eigenvalues (error ~ eps^(1/m)): compare loosely there.
    const double tol = 1e-4 * std::max(1.0, -l3);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(jerk[j], want3[j], tol) << "case " << i << ", seed " << kSeed;
    const std::vector<double> thrust = real_eigenvalues(thrust_loop(k));
    const std::vector<double> want2 = sorted({l1, l2});
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(thrust[j], want2[j], tol) << "case " << i << ", seed " << kSeed;
  }
}

// The controller uses design_axis_gains of its configured poles on each axis.
TEST(DesignAxisGains, ControllerUsesConfiguredPolesPerAxis) {
  InversionControllerConfig c;
  c.poles_xy = {-1.0, -2.0, -6.0};
  c.poles_z = {-3.0, -4.0, -9.0};
  const InversionController ctrl(c);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d poles = axis < 2 ? c.poles_xy : c.poles_z;
    const std::vector<double> got = real_eigenvalues(jerk_loop(ctrl.gains(axis)));
    const std::vector<double> want = sorted({poles[0], poles[1], poles[2]});
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(got[j], want[j], 1e-9) << "axis " << axis;
  }
  const std::vector<double> z = real_eigenvalues(thrust_loop(ctrl.gains(2)));
  EXPECT_NEAR(z[0], -4.0, 1e-9);
  EXPECT_NEAR(z[1], -3.0, 1e-9);
}

// Poles must be stable and the jerk loop the fastest.
TEST(DesignAxisGains, RejectsBadPoles) {
  EXPECT_THROW(design_axis_gains(Eigen::Vector3d(-1.0, 0.0, -5.0)), std::invalid_argument);
  EXPECT_THROW(design_axis_gains(Eigen::Vector3d(-1.0, -6.0, -5.0)), std::invalid_argument);
  EXPECT_THROW(design_axis_gains(Eigen::Vector3d(-1.0, -2.0, std::nan(""))), std::invalid_argument);
}

// A point-mass multicopter whose rates and thrust follow the command at once (ideal inner loops);
// the accelerometer sees the thrust actually applied.
struct IdealVehicle {
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_W{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d R_WB{Eigen::Matrix3d::Identity()};
  double thrust{kG};
  std::uint64_t stamp_ns{1'000'000'000};

  Eigen::Vector3d acceleration() const { return thrust * R_WB.col(2) - Eigen::Vector3d(0, 0, kG); }  // (2)
  ControllerState state() const {
    ControllerState s;
    s.stamp_ns = stamp_ns;
    s.p_W = p_W;
    s.v_W = v_W;
    s.a_W = acceleration();
    s.q_WB = Eigen::Quaterniond(R_WB);
    return s;
  }
  void step(const PositionCommand& c) {
    thrust = c.thrust;
    const Eigen::Vector3d a = acceleration();
    p_W += v_W * kDt + 0.5 * a * kDt * kDt;
    v_W += a * kDt;
    const Eigen::Vector3d dphi = c.w_cmd_B * kDt;
    if (dphi.norm() > 0.0) R_WB = R_WB * Eigen::AngleAxisd(dphi.norm(), dphi.normalized()).toRotationMatrix();
    stamp_ns += 1'000'000;
  }
};

// RK4 step of dx/dt = M x.
template <class M, class V>
V rk4(const M& m, const V& x, double h) {
  const V k1 = m * x;
  const V k2 = m * (x + 0.5 * h * k1);
  const V k3 = m * (x + 0.5 * h * k2);
  const V k4 = m * (x + h * k3);
  return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Small offsets (linear regime): the real controller on the ideal vehicle follows the linear loops
// A - b_j K_j (x, y) and the thrust loop (z) that the configured poles were placed for.
TEST(ClosedLoop, SmallOffsetsFollowLinearModel) {
  InversionControllerConfig c;
  c.accel_filter_cutoff_hz = 0.0;  // the filter is not part of the linear model
  InversionController ctrl(c);
  ctrl.set_hover_setpoint(Eigen::Vector3d::Zero(), 0.0);
  IdealVehicle vehicle;
  const Eigen::Vector3d p0(0.01, -0.02, 0.015);  // m
  vehicle.p_W = p0;
  const Eigen::Matrix3d m_xy = jerk_loop(ctrl.gains(0));
  const Eigen::Matrix2d m_z = thrust_loop(ctrl.gains(2));
  Eigen::Vector3d x_lin(-p0.x(), 0, 0), y_lin(-p0.y(), 0, 0);  // errors x_ref - x
  Eigen::Vector2d z_lin(-p0.z(), 0);
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    vehicle.step(ctrl.update(vehicle.state(), ActiveTrajectory{}));
    x_lin = rk4(m_xy, x_lin, kDt);
    y_lin = rk4(m_xy, y_lin, kDt);
    z_lin = rk4(m_z, z_lin, kDt);
    const Eigen::Vector3d predicted(-x_lin[0], -y_lin[0], -z_lin[0]);
    worst = std::max(worst, (vehicle.p_W - predicted).norm());
  }
  // Only the acceleration measured one step late and second-order terms differ: 0.04 % of |p0|
  // here; a 10 % error in one gain gives 1.4 %.
  EXPECT_LT(worst, 2e-3 * p0.norm());
  EXPECT_LT(vehicle.p_W.norm(), 1e-4);
}

// Large offsets (1 m, 1 rad yaw): the real controller brings the ideal vehicle to the setpoint.
TEST(ClosedLoop, LargeOffsetsConverge) {
  InversionController ctrl{InversionControllerConfig{}};
  const Eigen::Vector3d target(1.0, -1.0, 2.0);
  ctrl.set_hover_setpoint(target, 1.0);
  IdealVehicle vehicle;
  for (int k = 0; k < 10000; ++k) {
    const PositionCommand cmd = ctrl.update(vehicle.state(), ActiveTrajectory{});
    ASSERT_FALSE(cmd.has(kFallback)) << "step " << k;
    ASSERT_TRUE(cmd.w_cmd_B.allFinite() && std::isfinite(cmd.thrust)) << "step " << k;
    vehicle.step(cmd);
  }
  EXPECT_LT((vehicle.p_W - target).norm(), 1e-3);
  EXPECT_LT(vehicle.v_W.norm(), 1e-3);
  EXPECT_NEAR(std::atan2(vehicle.R_WB(1, 0), vehicle.R_WB(0, 0)), 1.0, 1e-3);
}
}  // namespace
}  // namespace mavstack::position_control
