#include "mavstack/sim/rigid_body.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mavstack::sim {
namespace {

constexpr double kMass = 1.5;            // kg
constexpr double kDuration = 1.0;        // s
constexpr double kReferenceStep = 1e-4;  // s: its error is ~(1e-4 / 5e-3)^4 = 6e-8 of the finest

// A smooth, time-varying, fully coupled case: asymmetric inertia with products, a tumbling
// initial rate, and force and torque that vary in time and with the attitude.
RigidBodyRate smooth_rate(double t, const RigidBodyState& x) {
  Eigen::Matrix3d inertia;
  inertia << 0.035, 0.002, -0.001, 0.002, 0.046, 0.003, -0.001, 0.003, 0.098;
  const Eigen::Vector3d force_W =
      x.q_WB.normalized() * Eigen::Vector3d(std::sin(2.0 * t), 0.5, 15.0) -
      Eigen::Vector3d(0.0, 0.0, kMass * 9.81);
  const Eigen::Vector3d torque_B(0.02 * std::sin(3.0 * t), 0.01 * std::cos(5.0 * t), 0.005);
  return rigid_body_rate(x, force_W, torque_B, kMass, inertia, inertia.inverse());
}

RigidBodyState integrate(double h) {
  RigidBodyState x;
  x.w_B = Eigen::Vector3d(1.0, -2.0, 0.5);
  const int steps = static_cast<int>(std::lround(kDuration / h));
  for (int k = 0; k < steps; ++k) {
    const double t0 = k * h;
    x = rk4_step(x, h,
                 [t0](double tau, const RigidBodyState& s) { return smooth_rate(t0 + tau, s); });
  }
  return x;
}

double state_error(const RigidBodyState& a, const RigidBodyState& b) {
  return (a.p_W - b.p_W).norm() + (a.v_W - b.v_W).norm() + a.q_WB.angularDistance(b.q_WB) +
         (a.w_B - b.w_B).norm();
}

// RK4's global error is O(h^4): halving the step divides it by ~16 (order log2 ratio ~ 4).
TEST(RigidBodyRk4, ErrorConvergesAtFourthOrder) {
  const RigidBodyState reference = integrate(kReferenceStep);
  const double steps[] = {0.02, 0.01, 0.005};
  double errors[3];
  for (int i = 0; i < 3; ++i) {
    errors[i] = state_error(integrate(steps[i]), reference);
  }
  for (int i = 0; i + 1 < 3; ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    EXPECT_GT(order, 3.7) << "h = " << steps[i] << ": errors " << errors[i] << ", "
                          << errors[i + 1];
    EXPECT_LT(order, 4.3) << "h = " << steps[i] << ": errors " << errors[i] << ", "
                          << errors[i + 1];
  }
  EXPECT_LT(errors[2], 1e-6);  // and the error itself is small at 5 ms
}

// The end-of-step normalization keeps the attitude a rotation.
TEST(RigidBodyRk4, QuaternionStaysUnit) {
  const RigidBodyState x = integrate(0.01);
  EXPECT_NEAR(x.q_WB.norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace mavstack::sim
