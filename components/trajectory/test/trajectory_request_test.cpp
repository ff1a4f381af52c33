#include "mavstack/trajectory/trajectory_request.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mavstack::trajectory {
namespace {
constexpr double kPi = 3.14159265358979323846;

TrajectoryRequest square_request() {
  TrajectoryRequest r;
  for (const auto& p : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1.5, 0, 1), Eigen::Vector3d(1.5, 1.5, 1),
                        Eigen::Vector3d(0, 1.5, 1), Eigen::Vector3d(0, 0, 1)}) {
    WaypointRequest w;
    w.position_W = p;
    r.waypoints.push_back(w);
  }
  r.limits.max[0] = 2.0;
  r.limits.max[1] = 2.5;
  return r;
}

TrajectoryServiceConfig fenced() {
  TrajectoryServiceConfig c;
  c.max_segments = 8;
  c.geofence_min_W = Eigen::Vector3d(-5, -5, 0);
  c.geofence_max_W = Eigen::Vector3d(5, 5, 4);
  return c;
}

void expect_rejected(const TrajectoryRequest& r, const std::string& key, const std::string& reason_part) {
  const PlanOutcome out = plan_trajectory(r, fenced());
  ASSERT_TRUE(out.rejection.has_value()) << key;
  EXPECT_FALSE(out.plan.has_value());
  EXPECT_EQ(out.rejection->key, key);
  EXPECT_NE(out.rejection->reason.find(reason_part), std::string::npos) << out.rejection->message();
}

// A valid request plans: the waypoints are hit and the allocation report is filled.
TEST(PlanTrajectory, AcceptsTheSquare) {
  const PlanOutcome out = plan_trajectory(square_request(), fenced());
  ASSERT_TRUE(out.plan.has_value()) << out.rejection->message();
  EXPECT_EQ(out.plan->trajectory.segment_count(), 4u);
  EXPECT_GT(out.plan->allocation.total_time_s, 0.0);
  EXPECT_NEAR((out.plan->trajectory.sample(out.plan->trajectory.duration()).p_W - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-9);
}

// Every rejection of the service names the field and the reason: a bad request is answered with why.
TEST(PlanTrajectory, RejectsEveryBadRequestKindWithItsReason) {
  TrajectoryRequest r = square_request();
  r.waypoints.resize(1);
  expect_rejected(r, "waypoints", "need at least 2 waypoints, got 1");

  r = square_request();
  r.waypoints[2].position_W.y() = std::nan("");
  expect_rejected(r, "waypoints[2].position", "must be finite");
  r = square_request();
  r.waypoints[1].yaw = std::numeric_limits<double>::infinity();
  expect_rejected(r, "waypoints[1].yaw", "must be finite");
  r = square_request();
  r.waypoints[1].derivatives_W[0] = Eigen::Vector3d(0, std::nan(""), 0);
  expect_rejected(r, "waypoints[1].velocity", "must be finite");

  r = square_request();
  r.waypoints[3].position_W = r.waypoints[2].position_W;
  expect_rejected(r, "waypoints[3].position", "repeats the previous waypoint");
  // Closer than 1 um is the same point (fuzz_trajectory: 1e-43 m apart planned in subnormal numbers).
  r = square_request();
  r.waypoints[3].position_W = r.waypoints[2].position_W + Eigen::Vector3d(1.3e-43, 0.0, 0.0);
  expect_rejected(r, "waypoints[3].position", "repeats the previous waypoint");

  r = square_request();
  r.limits.max[1] = 0.0;
  expect_rejected(r, "limits.acceleration", "must be > 0");
  r = square_request();
  r.limits.max[0] = std::nan("");
  expect_rejected(r, "limits.velocity", "must be > 0");
  r = square_request();
  r.segment_times_s = {1.0, -1.0, 1.0, 1.0};
  expect_rejected(r, "segment_times[1]", "must be finite and > 0");
  r = square_request();
  r.segment_times_s = {1.0, 1.0};
  expect_rejected(r, "segment_times", "expected 4 durations");

  r = square_request();
  while (r.waypoints.size() < 10) {
    WaypointRequest w;
    w.position_W = Eigen::Vector3d(0.1 * static_cast<double>(r.waypoints.size()), 0, 1);
    r.waypoints.push_back(w);
  }
  expect_rejected(r, "waypoints", "9 segments exceed the maximum of 8");

  r = square_request();
  r.waypoints[2].position_W.z() = 4.5;
  expect_rejected(r, "waypoints[2].position", "outside the geofence");

  r = square_request();
  r.degree = 5;
  expect_rejected(r, "degree", "5 is below the minimum 6 for 5 waypoints");
  r = square_request();
  r.waypoints.resize(2);
  r.degree = 8;
  expect_rejected(r, "degree", "8 is below the minimum 9 for 2 waypoints");
  r = square_request();
  r.degree = 13;
  expect_rejected(r, "degree", "above the maximum 12");

  r = square_request();
  r.limits = DerivativeLimits{};
  expect_rejected(r, "", "give segment_times or at least one limit");
  r = square_request();
  r.waypoints[1].derivatives_W[0] = Eigen::Vector3d(3.0, 0, 0);
  expect_rejected(r, "waypoints[1].velocity", "exceeds the limit 2");
}

// Yaw from 170 deg to -170 deg turns +20 deg (across pi), not -340 deg; a missing yaw holds.
TEST(UnwrappedYaw, TakesTheShortWayAcrossPi) {
  std::vector<WaypointRequest> w(4);
  w[0].yaw = 170.0 * kPi / 180.0;
  w[1].yaw = -170.0 * kPi / 180.0;
  w[3].yaw = 170.0 * kPi / 180.0;
  const std::vector<double> y = unwrapped_yaw(w);
  EXPECT_NEAR(y[1], 190.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(y[2], y[1], 0.0);
  EXPECT_NEAR(y[3], 170.0 * kPi / 180.0, 1e-12);
  std::vector<WaypointRequest> none(2);
  EXPECT_EQ(unwrapped_yaw(none), std::vector<double>({0.0, 0.0}));
}

// The planned yaw never leaves the short arc between the unwrapped waypoints' yaw.
TEST(PlanTrajectory, YawCrossesPiTheShortWay) {
  TrajectoryRequest r = square_request();
  r.waypoints[0].yaw = 3.0;
  r.waypoints[1].yaw = -3.0;  // +0.283 rad across pi
  const PlanOutcome out = plan_trajectory(r, fenced());
  ASSERT_TRUE(out.plan.has_value());
  const auto& traj = out.plan->trajectory;
  const double t1 = traj.segments()[0].duration_s;
  EXPECT_NEAR(traj.sample(t1).yaw, 2.0 * kPi - 3.0, 1e-9);
  for (int i = 0; i <= 100; ++i) EXPECT_GT(traj.sample(t1 * i / 100.0).yaw, 2.9) << i;
}

// Given derivatives are imposed (Eq. 24): a velocity through an intermediate waypoint, fixed times.
TEST(PlanTrajectory, ImposesGivenDerivatives) {
  TrajectoryRequest r = square_request();
  r.segment_times_s = {1.0, 1.0, 1.0, 1.0};
  r.waypoints[2].derivatives_W[0] = Eigen::Vector3d(-0.5, 0.5, 0.0);
  const PlanOutcome out = plan_trajectory(r, fenced());
  ASSERT_TRUE(out.plan.has_value());
  EXPECT_NEAR((out.plan->trajectory.sample(2.0).v_W - Eigen::Vector3d(-0.5, 0.5, 0.0)).norm(), 0.0, 1e-9);
}
}  // namespace
}  // namespace mavstack::trajectory
