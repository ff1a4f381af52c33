// Flight metrics: truth against the flown reference per phase window, RMS and maximum by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "mavstack/scenario/flight_metrics.hpp"

namespace mavstack::scenario {
namespace {
constexpr std::uint64_t kS = 1'000'000'000ull;
constexpr std::uint64_t kMs = 1'000'000ull;
constexpr std::uint64_t kStart = 3 * kS;  // the trajectory's start
constexpr double kMotionS = 2.0;          // x(t) = t m for t in [0, 2 s], held at x = 2 m after

// x_W(t) = t, y = z = yaw = 0 for kMotionS.
trajectory::PiecewisePolynomial ramp_x() {
  trajectory::Segment s;
  s.duration_s = kMotionS;
  s.coefficients = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, 2);
  s.coefficients(0, 1) = 1.0;
  return trajectory::PiecewisePolynomial({s});
}

std::vector<Phase> two_phases() {
  Phase fly;
  fly.name = "ramp";
  fly.request = trajectory::TrajectoryRequest{};
  fly.duration_s = 1.0;
  Phase hover;
  hover.name = "hover";
  hover.duration_s = 1.0;
  return {fly, hover};
}

// The reference is the trajectory at the stamp, its end point once it has finished, and the truth
// itself before it started.
TEST(FlightMetrics, ReferenceFollowsTheLatestStartedTrajectory) {
  FlightMetrics m(two_phases());
  const Eigen::Vector3d truth(9.0, 9.0, 9.0);
  EXPECT_EQ(m.reference_at(kStart, truth), truth);
  m.add_trajectory(ramp_x(), kStart);
  EXPECT_EQ(m.reference_at(kStart - 1, truth), truth);
  EXPECT_TRUE(m.reference_at(kStart + 500 * kMs, truth).isApprox(Eigen::Vector3d(0.5, 0.0, 0.0)));
  EXPECT_TRUE(m.reference_at(kStart + 10 * kS, truth).isApprox(Eigen::Vector3d(2.0, 0.0, 0.0)));
  m.add_trajectory(ramp_x(), kStart + 4 * kS);  // a second one takes over from its start
  EXPECT_TRUE(m.reference_at(kStart + 4 * kS + 250 * kMs, truth).isApprox(Eigen::Vector3d(0.25, 0.0, 0.0)));
}

// Errors (0, 0, 0.3), (0.4, 0, 0) during the motion and (0, 0.5, 0) in the settle time (reference held at
// x = 2): rms = sqrt((0.09 + 0.16 + 0.25) / 3), max 0.5, per axis by hand; samples outside every window
// (before the start, after the last end) are not counted, the hover's go to the hover.
TEST(FlightMetrics, PerPhaseRmsAndMaximumByHand) {
  std::vector<Phase> phases = two_phases();
  PhaseSchedule schedule(phases, kStart);
  FlightMetrics m(phases);
  m.add_trajectory(ramp_x(), kStart);
  m.add_window(schedule.fly(kStart, kMotionS));  // [3 s, 6 s)
  m.add_window(schedule.hold());                 // [6 s, 7 s)

  m.add_truth(kStart - kMs, Eigen::Vector3d(5.0, 5.0, 5.0));                 // before: not counted
  m.add_truth(kStart + 500 * kMs, Eigen::Vector3d(0.5, 0.0, 0.3));
  m.add_truth(kStart + 1 * kS, Eigen::Vector3d(1.4, 0.0, 0.0));
  m.add_truth(kStart + 2 * kS + 500 * kMs, Eigen::Vector3d(2.0, 0.5, 0.0));  // settle: reference held
  m.add_truth(kStart + 3 * kS, Eigen::Vector3d(2.0, 0.0, -0.2));              // hover phase
  m.add_truth(kStart + 4 * kS, Eigen::Vector3d(7.0, 7.0, 7.0));               // after the end: not counted

  const ErrorStats& ramp = m.phases()[0].error;
  EXPECT_EQ(m.phases()[0].name, "ramp");
  EXPECT_EQ(ramp.samples, 3u);
  EXPECT_NEAR(ramp.rms_m(), std::sqrt(0.5 / 3.0), 1e-12);
  EXPECT_NEAR(ramp.max_m, 0.5, 1e-12);
  EXPECT_NEAR(ramp.rms_axis_m().x(), std::sqrt(0.16 / 3.0), 1e-12);
  EXPECT_NEAR(ramp.rms_axis_m().y(), std::sqrt(0.25 / 3.0), 1e-12);
  EXPECT_NEAR(ramp.rms_axis_m().z(), std::sqrt(0.09 / 3.0), 1e-12);
  EXPECT_TRUE(ramp.max_axis_m.isApprox(Eigen::Vector3d(0.4, 0.5, 0.3), 1e-12));
  EXPECT_NEAR(ramp.duration_s(), 2.0, 1e-12);  // first to last counted stamp

  const ErrorStats& hover = m.phases()[1].error;
  EXPECT_EQ(m.phases()[1].name, "hover");
  EXPECT_EQ(hover.samples, 1u);
  EXPECT_NEAR(hover.rms_m(), 0.2, 1e-12);
}

// Without windows nothing is counted (the ground station measures only once the schedule exists).
TEST(FlightMetrics, NothingCountedWithoutWindows) {
  FlightMetrics m(two_phases());
  m.add_truth(kStart, Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_EQ(m.phases()[0].error.samples, 0u);
  EXPECT_EQ(m.phases()[1].error.samples, 0u);
}
}  // namespace
}  // namespace mavstack::scenario
