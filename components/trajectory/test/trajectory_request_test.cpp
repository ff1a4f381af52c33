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

// Waypoints inside the fence do not make a trajectory inside it: climbing through z = 3.9 at 3 m/s
// overshoots the 4 m ceiling between waypoints. The rejection names the segment and how far it goes;
// the same request under a higher ceiling plans, and its sampled maximum confirms the bound.
TEST(PlanTrajectory, RejectsASegmentThatLeavesTheGeofenceBetweenWaypoints) {
  TrajectoryRequest r;
  for (const auto& p : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 3.9), Eigen::Vector3d(2, 0, 2)}) {
    WaypointRequest w;
    w.position_W = p;
    r.waypoints.push_back(w);
  }
  r.waypoints[1].derivatives_W[0] = Eigen::Vector3d(1, 0, 3);
  r.segment_times_s = {1.5, 1.5};
  for (const WaypointRequest& w : r.waypoints) ASSERT_LE(w.position_W.z(), fenced().geofence_max_W.z());
  const PlanOutcome out = plan_trajectory(r, fenced());
  ASSERT_TRUE(out.rejection.has_value());
  EXPECT_EQ(out.rejection->key, "waypoints");
  EXPECT_NE(out.rejection->reason.find("segment 1 (waypoints 1 to 2) leaves the geofence between them: z reaches"),
            std::string::npos)
      << out.rejection->message();

  TrajectoryServiceConfig high = fenced();
  high.geofence_max_W.z() = 10.0;
  const PlanOutcome free = plan_trajectory(r, high);
  ASSERT_TRUE(free.plan.has_value()) << free.rejection->message();
  double z_max = 0.0;
  const double T = free.plan->trajectory.duration();
  for (int i = 0; i <= 3000; ++i) z_max = std::max(z_max, free.plan->trajectory.sample(T * i / 3000.0).p_W.z());
  EXPECT_GT(z_max, 4.0);  // the excursion is real, not an artefact of the bound
  const std::string reported = out.rejection->reason.substr(out.rejection->reason.find("reaches ") + 8);
  EXPECT_NEAR(std::stod(reported), z_max, 1e-3 * z_max);  // certified: within the 1e-6 tolerance + printing
  EXPECT_GE(std::stod(reported) * (1 + 1e-5), z_max);

  // Touching the fence is not leaving it: a take-off from the floor z = 0 plans.
  TrajectoryRequest takeoff;
  takeoff.waypoints.resize(2);
  takeoff.waypoints[0].position_W = Eigen::Vector3d(0, 0, 0);
  takeoff.waypoints[1].position_W = Eigen::Vector3d(0, 0, 1);
  takeoff.limits.max[0] = 1.0;
  const PlanOutcome up = plan_trajectory(takeoff, fenced());
  EXPECT_TRUE(up.plan.has_value()) << up.rejection->message();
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
  expect_rejected(r, "segment_times[1]", "must be in [0.001, 100000] s, got -1");
  // Physical plausibility, whatever the geofence (fuzz_trajectory: a waypoint at 1.1e31 m planned a segment
  // of 1.4e31 s whose derivative bounds overflowed).
  r = square_request();
  r.segment_times_s = {1.0, 1.0, 2e5, 1.0};
  expect_rejected(r, "segment_times[2]", "must be in [0.001, 100000] s, got 200000");
  r = square_request();
  r.waypoints[1].position_W.y() = 1.1e31;
  TrajectoryServiceConfig open;  // no geofence
  open.geofence_min_W.setConstant(-std::numeric_limits<double>::infinity());
  open.geofence_max_W.setConstant(std::numeric_limits<double>::infinity());
  const PlanOutcome far = plan_trajectory(r, open);
  ASSERT_TRUE(far.rejection.has_value());
  EXPECT_EQ(far.rejection->key, "waypoints[1].position");
  EXPECT_NE(far.rejection->reason.find("each coordinate must be in [-100000, 100000] m"), std::string::npos)
      << far.rejection->reason;
  r = square_request();
  r.limits.max[0] = 1e5;
  expect_rejected(r, "limits.velocity", "must be in [0.001, 10000] m/s^n or unset, got 100000");
  r = square_request();
  r.limits.max[1] = 1e-4;
  expect_rejected(r, "limits.acceleration", "must be in [0.001, 10000] m/s^n or unset, got 0.0001");
  r = square_request();
  r.segment_times_s = {1.0, 1.0, 1.0, 1.0};
  r.waypoints[2].derivatives_W[1] = Eigen::Vector3d(0, -2e4, 0);
  expect_rejected(r, "waypoints[2].acceleration", "each component must be in [-10000, 10000] m/s^n");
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
