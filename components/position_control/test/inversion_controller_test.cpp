#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "mavstack/position_control/inversion_controller.hpp"
#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::position_control {
namespace {
using trajectory::PiecewisePolynomial;
using trajectory::Segment;

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;
constexpr std::uint64_t kStartNs = 5'000'000'000;  // trajectory t = 0
constexpr std::uint64_t kMs = 1'000'000;
const Eigen::Vector3d kZ(0.0, 0.0, 1.0);

double deg(double d) { return d * kPi / 180.0; }

// ---- analytic flat outputs: sums of sinusoids plus a line, per axis x, y, z, yaw ----
struct Sinusoid {
  double amplitude, omega, phase;
};
struct AnalyticAxis {
  double offset{0.0}, slope{0.0};
  std::vector<Sinusoid> terms;
  double derivative(int k, double t) const {
    double v = k == 0 ? offset + slope * t : (k == 1 ? slope : 0.0);
    for (const Sinusoid& s : terms) v += s.amplitude * std::pow(s.omega, k) * std::cos(s.omega * t + s.phase + k * kPi / 2);
    return v;
  }
};
struct AnalyticTrajectory {
  AnalyticAxis axis[4];  // x, y, z, yaw
  Eigen::Vector3d d(int k, double t) const {
    return {axis[0].derivative(k, t), axis[1].derivative(k, t), axis[2].derivative(k, t)};
  }
  double yaw(double t) const { return axis[3].derivative(0, t); }
};

// Degree-10 Taylor expansion at each segment start: c_k = f^(k)(t0) / k!.
PiecewisePolynomial taylor_fit(const AnalyticTrajectory& f, double duration, int segments) {
  constexpr int kDegree = 10;
  std::vector<Segment> segs(static_cast<std::size_t>(segments));
  const double h = duration / segments;
  for (int m = 0; m < segments; ++m) {
    Segment& s = segs[static_cast<std::size_t>(m)];
    s.duration_s = h;
    s.coefficients.resize(4, kDegree + 1);
    double factorial = 1.0;
    for (int k = 0; k <= kDegree; ++k) {
      if (k > 0) factorial *= k;
      for (int a = 0; a < 4; ++a) s.coefficients(a, k) = f.axis[a].derivative(k, m * h) / factorial;
    }
  }
  return PiecewisePolynomial(segs);
}

// The flat attitude, built independently of the controller: z_B along a + g z_W, yaw = heading
// of x_B (x_B normal to y_C = [-sin yaw, cos yaw, 0]).
Eigen::Matrix3d flat_attitude(const Eigen::Vector3d& a_W, double yaw) {
  const Eigen::Vector3d z_B = (a_W + kG * kZ).normalized();
  const Eigen::Vector3d y_C(-std::sin(yaw), std::cos(yaw), 0.0);
  const Eigen::Vector3d x_B = y_C.cross(z_B).normalized();
  Eigen::Matrix3d R;
  R << x_B, z_B.cross(x_B), z_B;
  return R;
}

Eigen::Matrix3d flat_attitude_at(const AnalyticTrajectory& f, double t) { return flat_attitude(f.d(2, t), f.yaw(t)); }

// Body rates by central differences: w = vee(R^T dR/dt).
Eigen::Vector3d flat_rates(const AnalyticTrajectory& f, double t) {
  constexpr double h = 1e-4;
  const Eigen::Matrix3d dR = (flat_attitude_at(f, t + h) - flat_attitude_at(f, t - h)) / (2.0 * h);
  const Eigen::Matrix3d S = flat_attitude_at(f, t).transpose() * dR;
  return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

ControllerState perfect_state(const AnalyticTrajectory& f, double t, std::uint64_t stamp_ns) {
  ControllerState s;
  s.stamp_ns = stamp_ns;
  s.p_W = f.d(0, t);
  s.v_W = f.d(1, t);
  s.a_W = f.d(2, t);
  s.q_WB = Eigen::Quaterniond(flat_attitude_at(f, t));
  return s;
}

AnalyticTrajectory circle(double radius, double omega, bool yaw_along_velocity) {
  AnalyticTrajectory f;
  f.axis[0].terms = {{radius, omega, 0.0}};
  f.axis[1].terms = {{radius, omega, -kPi / 2}};  // r sin(wt)
  f.axis[2].offset = 1.5;
  if (yaw_along_velocity) {
    f.axis[3].offset = kPi / 2;
    f.axis[3].slope = omega;  // crosses +-pi: the polynomial yaw is unwrapped
  } else {
    f.axis[3].offset = 0.4;
  }
  return f;
}

// 1:2 Lissajous figure-8 with height and yaw varying.
AnalyticTrajectory figure8(double omega) {
  AnalyticTrajectory f;
  f.axis[0].terms = {{2.0, omega, -kPi / 2}};
  f.axis[1].terms = {{1.0, 2.0 * omega, -kPi / 2}};
  f.axis[2].offset = 1.5;
  f.axis[2].terms = {{0.3, omega, 0.5}};
  f.axis[3].offset = 0.3;
  f.axis[3].terms = {{0.8, omega, -kPi / 2}};
  return f;
}

struct FlatnessError {
  double thrust{0.0}, rates{0.0}, fit{0.0};
};

// Feeds the perfect state every 50 ms to a fresh controller (filter starts on the measurement) and
// compares T and w_cmd with the flatness values; also checks the fit itself.
FlatnessError flatness_error(const AnalyticTrajectory& f, double duration, const InversionControllerConfig& c) {
  const PiecewisePolynomial poly = taylor_fit(f, duration, static_cast<int>(std::ceil(duration / 0.2)));
  FlatnessError worst;
  for (std::uint64_t ms = 0; ms <= static_cast<std::uint64_t>(duration * 1000.0) - 1; ms += 50) {
    const double t = static_cast<double>(ms) * 1e-3;
    const trajectory::FlatState ref = poly.sample(t);
    worst.fit = std::max({worst.fit, (ref.p_W - f.d(0, t)).norm(), (ref.j_W - f.d(3, t)).norm(),
                          std::abs(ref.yaw_rate - f.axis[3].derivative(1, t))});
    InversionController ctrl(c);
    const PositionCommand cmd = ctrl.update(perfect_state(f, t, kStartNs + ms * kMs), ActiveTrajectory{&poly, kStartNs});
    EXPECT_EQ(cmd.flags, 0u) << "t = " << t;
    worst.thrust = std::max(worst.thrust, std::abs(cmd.thrust - (f.d(2, t) + kG * kZ).norm()));
    worst.rates = std::max(worst.rates, (cmd.w_cmd_B - flat_rates(f, t)).norm());
  }
  return worst;
}

// (a) Differential flatness: on a circle at constant speed with yaw along the velocity (crossing
// +-pi), T = |a + g z_W| and w_cmd = vee(R^T dR/dt) for the perfect state.
TEST(InversionControllerFlatness, CircleWithTangentYaw) {
  const FlatnessError e = flatness_error(circle(2.0, 1.2, true), 2.0 * kPi / 1.2, InversionControllerConfig{});
  EXPECT_LT(e.fit, 1e-8);
  EXPECT_LT(e.thrust, 1e-8);
  EXPECT_LT(e.rates, 1e-6);
}

// (a) Same on the circle at constant yaw (tilt rotates under the body).
TEST(InversionControllerFlatness, CircleWithConstantYaw) {
  const FlatnessError e = flatness_error(circle(2.0, 1.2, false), 2.0 * kPi / 1.2, InversionControllerConfig{});
  EXPECT_LT(e.fit, 1e-8);
  EXPECT_LT(e.thrust, 1e-8);
  EXPECT_LT(e.rates, 1e-6);
}

// (a) Same on a 3-D figure-8 with varying yaw.
TEST(InversionControllerFlatness, Figure8WithVaryingYaw) {
  const FlatnessError e = flatness_error(figure8(0.8), 2.0 * kPi / 0.8, InversionControllerConfig{});
  EXPECT_LT(e.fit, 1e-8);
  EXPECT_LT(e.thrust, 1e-8);
  EXPECT_LT(e.rates, 1e-6);
}

// Eq. (8) as printed is only the small-tilt form: on the constant-yaw circle (16 deg tilt) it misses
// the true yaw rate by far more than the exact form's error; this is why the exact form is the default.
TEST(InversionControllerFlatness, Eq8FeedforwardIsOnlyApproximate) {
  InversionControllerConfig c;
  c.yaw_feedforward = YawFeedforward::kEq8;
  const FlatnessError e = flatness_error(circle(2.0, 1.2, false), 2.0 * kPi / 1.2, c);
  EXPECT_GT(e.rates, 1e-2);
  EXPECT_LT(e.thrust, 1e-8);  // T and w_x, w_y do not depend on the yaw feed-forward
}

ControllerState hover_state(const Eigen::Vector3d& p_W, const Eigen::Matrix3d& R_WB, std::uint64_t stamp_ns) {
  ControllerState s;
  s.stamp_ns = stamp_ns;
  s.p_W = p_W;
  s.q_WB = Eigen::Quaterniond(R_WB);
  return s;
}

Eigen::Matrix3d yaw_rotation(double yaw) { return Eigen::AngleAxisd(yaw, kZ).toRotationMatrix(); }

// (c) Reference 179 deg, heading -179 deg: the error is -2 deg (turn clockwise through 180), not 358.
TEST(InversionControllerYaw, WrapsAcrossPi) {
  const InversionControllerConfig c;
  const Eigen::Vector3d p(1.0, 2.0, 3.0);
  InversionController ctrl(c);
  ctrl.set_hover_setpoint(p, deg(179.0));
  PositionCommand cmd = ctrl.update(hover_state(p, yaw_rotation(deg(-179.0)), kStartNs), ActiveTrajectory{});
  EXPECT_NEAR(cmd.w_cmd_B.z(), c.yaw_kp * deg(-2.0), 1e-12);
  EXPECT_NEAR(cmd.w_cmd_B.head<2>().norm(), 0.0, 1e-12);

  InversionController mirrored(c);
  mirrored.set_hover_setpoint(p, deg(-179.0));
  cmd = mirrored.update(hover_state(p, yaw_rotation(deg(179.0)), kStartNs), ActiveTrajectory{});
  EXPECT_NEAR(cmd.w_cmd_B.z(), c.yaw_kp * deg(2.0), 1e-12);
}

// Unwrapped references (e.g. 2 pi + 10 deg) are compared modulo 2 pi.
TEST(InversionControllerYaw, ReferenceModuloTwoPi) {
  const InversionControllerConfig c;
  InversionController ctrl(c);
  ctrl.set_hover_setpoint(Eigen::Vector3d::Zero(), 2.0 * kPi + deg(10.0));
  const PositionCommand cmd = ctrl.update(hover_state(Eigen::Vector3d::Zero(), yaw_rotation(0.0), kStartNs), ActiveTrajectory{});
  EXPECT_NEAR(cmd.w_cmd_B.z(), c.yaw_kp * deg(10.0), 1e-12);
}

// Anti-windup: with a saturating constant error the integral term stops at yaw_integral_max.
TEST(InversionControllerYaw, IntegralIsBounded) {
  InversionControllerConfig c;
  c.yaw_kp = 0.0;
  c.yaw_ki = 1.0;
  c.yaw_integral_max = 0.3;
  InversionController ctrl(c);
  ctrl.set_hover_setpoint(Eigen::Vector3d::Zero(), 0.5);
  double w_z = 0.0;
  for (int k = 0; k < 5000; ++k) {
    w_z = ctrl.update(hover_state(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), kStartNs + k * kMs), ActiveTrajectory{})
              .w_cmd_B.z();
    ASSERT_LE(w_z, 0.3 + 1e-12) << "step " << k;
  }
  EXPECT_NEAR(w_z, 0.3, 1e-12);  // 0.5 rad * 5 s would be 2.5 rad/s without the bound
}

// Eq. (13) read as T = z_B . (u_a + g z_W): at the setpoint with the body tilted by 0.2 rad, T = g cos 0.2
// (the printed z_B . u_a + g would over-thrust).
TEST(InversionControllerThrust, ProjectsOnBodyZ) {
  InversionController ctrl{InversionControllerConfig{}};
  ctrl.set_hover_setpoint(Eigen::Vector3d::Zero(), 0.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const PositionCommand cmd = ctrl.update(hover_state(Eigen::Vector3d::Zero(), R, kStartNs), ActiveTrajectory{});
  EXPECT_NEAR(cmd.thrust, kG * std::cos(0.2), 1e-12);
}

// The measured acceleration is low-passed on the stamps: a 1 m/s^2 step in a_y after dt gives
// e_a = -dt / (tau + dt), seen in w_x = -y_B . u_j / T (Eq. 14) with T = g.
TEST(InversionControllerFilter, RunsOnStampIntervals) {
  const InversionControllerConfig c;
  const double tau = 1.0 / (2.0 * kPi * c.accel_filter_cutoff_hz);
  for (const std::uint64_t dt_ns : {kMs, 2 * kMs}) {
    InversionController ctrl(c);
    ctrl.set_hover_setpoint(Eigen::Vector3d::Zero(), 0.0);
    ControllerState s = hover_state(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), kStartNs);
    ctrl.update(s, ActiveTrajectory{});
    s.stamp_ns += dt_ns;
    s.a_W.y() = 1.0;
    const PositionCommand cmd = ctrl.update(s, ActiveTrajectory{});
    const double dt = static_cast<double>(dt_ns) * 1e-9;
    const double alpha = dt / (tau + dt);
    EXPECT_NEAR(cmd.w_cmd_B.x(), ctrl.gains(1)(1, 2) * alpha / kG, 1e-12) << "dt " << dt;
  }
}

// Without a trajectory the first update latches the measured position and heading.
TEST(InversionControllerHover, LatchesStateWithoutTrajectory) {
  InversionController ctrl{InversionControllerConfig{}};
  const Eigen::Vector3d p(0.5, -1.0, 2.0);
  const PositionCommand cmd = ctrl.update(hover_state(p, yaw_rotation(0.7), kStartNs), ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kNoTrajectory));
  EXPECT_FALSE(cmd.has(kFallback));
  EXPECT_EQ(ctrl.hover_position_W(), p);
  EXPECT_NEAR(ctrl.hover_yaw(), 0.7, 1e-12);
  EXPECT_NEAR(cmd.w_cmd_B.norm(), 0.0, 1e-12);
  EXPECT_NEAR(cmd.thrust, kG, 1e-12);
}

// After a trajectory is dropped the controller holds its last reference, not where the vehicle is.
TEST(InversionControllerHover, LatchesLastReferenceAfterTrajectory) {
  Segment seg;
  seg.duration_s = 2.0;
  seg.coefficients = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, 2);
  seg.coefficients.col(0) << 1.0, 2.0, 3.0, 0.5;
  seg.coefficients.col(1) << 0.5, 0.0, 0.0, 0.1;  // x = 1 + 0.5 t, yaw = 0.5 + 0.1 t
  const PiecewisePolynomial poly({seg});
  InversionController ctrl{InversionControllerConfig{}};
  const Eigen::Vector3d p(0.0, 0.0, 1.0);
  ctrl.update(hover_state(p, Eigen::Matrix3d::Identity(), kStartNs + 1000 * kMs), ActiveTrajectory{&poly, kStartNs});
  const PositionCommand cmd = ctrl.update(hover_state(p, Eigen::Matrix3d::Identity(), kStartNs + 1001 * kMs), ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kNoTrajectory));
  EXPECT_NEAR((ctrl.hover_position_W() - Eigen::Vector3d(1.5, 2.0, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(ctrl.hover_yaw(), 0.6, 1e-12);
  EXPECT_EQ(cmd.p_ref_W, ctrl.hover_position_W());
}

// set_hover_setpoint() wins over the latch.
TEST(InversionControllerHover, ExplicitSetpoint) {
  InversionController ctrl{InversionControllerConfig{}};
  ctrl.set_hover_setpoint(Eigen::Vector3d(0.0, 0.0, 5.0), 0.0);
  const PositionCommand cmd = ctrl.update(hover_state(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), kStartNs), ActiveTrajectory{});
  EXPECT_EQ(ctrl.hover_position_W(), Eigen::Vector3d(0.0, 0.0, 5.0));
  // 5 m below: u_a,z = kp 5 = 8.75 * 5 -> T = g + 43.75 clamps at thrust_max.
  EXPECT_TRUE(cmd.has(kThrustLimited));
  EXPECT_EQ(cmd.thrust, InversionControllerConfig{}.thrust_max);
}

void expect_finite(const PositionCommand& cmd) {
  EXPECT_TRUE(cmd.w_cmd_B.allFinite());
  EXPECT_TRUE(std::isfinite(cmd.thrust));
}

// (d) A NaN in the state gives the flagged fallback: hover thrust, level attitude, finite.
TEST(InversionControllerSafety, NanStateFallsBack) {
  InversionController ctrl{InversionControllerConfig{}};
  ControllerState s = hover_state(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), kStartNs);
  s.v_W.x() = std::nan("");
  const PositionCommand cmd = ctrl.update(s, ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kFallback));
  EXPECT_TRUE(cmd.has(kStateInvalid));
  expect_finite(cmd);
  EXPECT_EQ(cmd.thrust, kG);
  EXPECT_EQ(cmd.w_cmd_B, Eigen::Vector3d::Zero());
}

// (d) Fallback levels a rolled vehicle: roll 0.3 rad -> w_x = -gain sin 0.3; a NaN attitude -> zero rates.
TEST(InversionControllerSafety, FallbackLevelsOrHoldsRates) {
  const InversionControllerConfig c;
  InversionController ctrl(c);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  ControllerState s = hover_state(Eigen::Vector3d::Zero(), R, kStartNs);
  s.valid = false;
  PositionCommand cmd = ctrl.update(s, ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kFallback));
  EXPECT_NEAR(cmd.w_cmd_B.x(), -c.fallback_level_gain * std::sin(0.3), 1e-12);
  EXPECT_NEAR(cmd.w_cmd_B.y(), 0.0, 1e-12);
  EXPECT_EQ(cmd.w_cmd_B.z(), 0.0);
  s.q_WB.coeffs().setConstant(std::nan(""));
  s.stamp_ns += kMs;
  cmd = ctrl.update(s, ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kStateInvalid));
  EXPECT_EQ(cmd.w_cmd_B, Eigen::Vector3d::Zero());
  EXPECT_EQ(cmd.thrust, kG);
}

// (d) Free fall, a_ref = -g z_W: T would be 0; it is clamped to thrust_min and the rates
// w_y = x_B . j / thrust_min (Eq. 14) stay finite.
TEST(InversionControllerSafety, FreeFallClampsThrust) {
  const InversionControllerConfig c;
  Segment seg;
  seg.duration_s = 2.0;
  seg.coefficients = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, 4);
  seg.coefficients(0, 3) = 0.1;        // x = 0.1 t^3: j_x = 0.6
  seg.coefficients(2, 0) = 20.0;
  seg.coefficients(2, 2) = -0.5 * kG;  // z = 20 - g t^2 / 2
  const PiecewisePolynomial poly({seg});
  const double t = 0.5;
  const trajectory::FlatState ref = poly.sample(t);
  ControllerState s = hover_state(ref.p_W, Eigen::Matrix3d::Identity(), kStartNs + 500 * kMs);
  s.v_W = ref.v_W;
  s.a_W = ref.a_W;
  InversionController ctrl(c);
  const PositionCommand cmd = ctrl.update(s, ActiveTrajectory{&poly, kStartNs});
  EXPECT_TRUE(cmd.has(kThrustLimited));
  EXPECT_FALSE(cmd.has(kFallback));
  EXPECT_EQ(cmd.thrust, c.thrust_min);
  expect_finite(cmd);
  EXPECT_NEAR(cmd.w_cmd_B.y(), 0.6 / c.thrust_min, 1e-12);
  EXPECT_NEAR(cmd.w_cmd_B.x(), 0.0, 1e-12);
}

// (d) Huge lateral errors saturate |(w_x, w_y)| at max_rate_xy, keeping the direction.
TEST(InversionControllerSafety, RatesLimitedKeepingDirection) {
  const InversionControllerConfig c;
  InversionController ctrl(c);
  ctrl.set_hover_setpoint(Eigen::Vector3d(100.0, 50.0, 0.0), 0.0);
  const PositionCommand cmd = ctrl.update(hover_state(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), kStartNs), ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kRateLimited));
  EXPECT_NEAR(cmd.w_cmd_B.head<2>().norm(), c.max_rate_xy, 1e-12);
  // Level body: w_x = -u_j,y / T, w_y = u_j,x / T with u_j = kj_p e_p: direction (-50, 100).
  EXPECT_NEAR(cmd.w_cmd_B.x() / cmd.w_cmd_B.y(), -0.5, 1e-12);
}

// (d) Caller-declared staleness, a stamp going back and a gap beyond max_state_gap_s fall back;
// each time the next regular stamp flies normally again.
TEST(InversionControllerSafety, StaleStatesFallBack) {
  const InversionControllerConfig c;
  InversionController ctrl(c);
  ControllerState s = hover_state(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), kStartNs);
  EXPECT_FALSE(ctrl.update(s, ActiveTrajectory{}).has(kFallback));

  s.stamp_ns += kMs;
  s.stale = true;
  PositionCommand cmd = ctrl.update(s, ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kFallback) && cmd.has(kStateStale));
  s.stale = false;
  s.stamp_ns += kMs;
  EXPECT_FALSE(ctrl.update(s, ActiveTrajectory{}).has(kFallback));

  s.stamp_ns -= 3 * kMs;  // back in time
  cmd = ctrl.update(s, ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kFallback) && cmd.has(kStateStale));
  expect_finite(cmd);
  s.stamp_ns += kMs;
  EXPECT_FALSE(ctrl.update(s, ActiveTrajectory{}).has(kFallback));

  s.stamp_ns += static_cast<std::uint64_t>(c.max_state_gap_s * 1e9) + 1;  // gap
  cmd = ctrl.update(s, ActiveTrajectory{});
  EXPECT_TRUE(cmd.has(kFallback) && cmd.has(kStateStale));
  EXPECT_EQ(cmd.thrust, kG);
  s.stamp_ns += kMs;
  EXPECT_FALSE(ctrl.update(s, ActiveTrajectory{}).has(kFallback));
}
}  // namespace
}  // namespace mavstack::position_control
