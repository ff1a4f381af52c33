#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "trajectory_service_conversions.hpp"

namespace mavstack::trajectory {
namespace {
// A request survives the message both ways: waypoints, held yaw, fixed derivatives, objective, limits
// (infinite = 0 in the message), degree and segment times.
TEST(TrajectoryServiceConversions, RequestRoundTrip) {
  TrajectoryRequest r;
  WaypointRequest a, b, c;
  a.position_W = Eigen::Vector3d(0, 0, 1);
  a.yaw = 0.5;
  b.position_W = Eigen::Vector3d(1, 2, 1);
  b.derivatives_W[0] = Eigen::Vector3d(0.5, 0, 0);
  c.position_W = Eigen::Vector3d(2, 2, 2);
  c.yaw = -3.0;
  r.waypoints = {a, b, c};
  r.optimize = Objective::kSnap;
  r.degree = 9;
  r.limits.max = {2.0, 2.5, std::numeric_limits<double>::infinity(), 40.0};
  const msg::TrajectoryRequest m = to_msg(r, 7, false, 123);
  EXPECT_EQ(m.request_id(), 7u);
  EXPECT_EQ(m.waypoints()[1].yaw(), 0.5);  // held from the previous waypoint
  EXPECT_EQ(m.j_max(), 0.0);
  const auto back = to_core(m, std::nullopt);
  const TrajectoryRequest& q = std::get<TrajectoryRequest>(back);
  ASSERT_EQ(q.waypoints.size(), 3u);
  EXPECT_EQ(q.waypoints[1].position_W, b.position_W);
  ASSERT_TRUE(q.waypoints[1].derivatives_W[0].has_value());
  EXPECT_EQ(*q.waypoints[1].derivatives_W[0], Eigen::Vector3d(0.5, 0, 0));
  EXPECT_FALSE(q.waypoints[1].derivatives_W[1].has_value());
  EXPECT_EQ(*q.waypoints[2].yaw, -3.0);
  EXPECT_EQ(q.optimize, Objective::kSnap);
  EXPECT_EQ(q.degree, 9);
  EXPECT_EQ(q.limits.max[0], 2.0);
  EXPECT_TRUE(std::isinf(q.limits.max[2]));
  EXPECT_EQ(q.limits.max[3], 40.0);
}

// start_from_current prepends the vehicle's position and yaw, and is refused without a state.
TEST(TrajectoryServiceConversions, StartFromCurrent) {
  TrajectoryRequest r;
  WaypointRequest a;
  a.position_W = Eigen::Vector3d(0, 0, 1);
  r.waypoints = {a};
  const msg::TrajectoryRequest m = to_msg(r, 1, true, 0);
  EXPECT_TRUE(std::holds_alternative<Rejection>(to_core(m, std::nullopt)));
  const auto with = to_core(m, CurrentReference{Eigen::Vector3d(0, 0, 0.2), 1.0});
  const TrajectoryRequest& q = std::get<TrajectoryRequest>(with);
  ASSERT_EQ(q.waypoints.size(), 2u);
  EXPECT_EQ(q.waypoints[0].position_W, Eigen::Vector3d(0, 0, 0.2));
  EXPECT_EQ(*q.waypoints[0].yaw, 1.0);
}
}  // namespace
}  // namespace mavstack::trajectory
