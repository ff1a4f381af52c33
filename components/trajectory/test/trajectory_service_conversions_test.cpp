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
constexpr std::uint64_t kMs = 1'000'000;
constexpr std::uint64_t kHour = 3'600'000 * kMs;
constexpr std::uint64_t kMaxLead = 60'000 * kMs;

// Issue 21: one vehicle state stamped an hour ahead made every later trajectory start an hour late
// (never). The service's now stays on the vehicle's timeline: the far-future state is rejected, and
// trajectories start at the last accepted state's stamp.
TEST(ServiceClock, FarFutureStateIsNotAdoptedAsNow) {
  ServiceClock clock(kMaxLead);
  std::uint64_t seq = 1;
  for (std::uint64_t t = 0; t <= 1000 * kMs; t += 20 * kMs) ASSERT_TRUE(clock.on_state(t, seq++, true));
  EXPECT_FALSE(clock.on_state(1000 * kMs + kHour, seq++, true));
  EXPECT_EQ(clock.now(990 * kMs), 1000 * kMs);  // a request stamped before the latest state
  EXPECT_TRUE(clock.on_state(1020 * kMs, seq++, true));
  EXPECT_EQ(clock.now(1000 * kMs), 1020 * kMs);
  EXPECT_EQ(clock.state_counters().future, 1u);
  EXPECT_FALSE(clock.on_state(1040 * kMs, seq++, false)) << "a NaN state";
  EXPECT_EQ(clock.now(0), 1020 * kMs);
}

// A request stamped ahead of the last state asks for a later start (the next phase's, seconds ahead) and
// gets it, up to max_lead_ns; one from further ahead starts now. Without any state its stamp is all there is.
TEST(ServiceClock, RequestStampIsUsedUpToTheMaximumLead) {
  ServiceClock clock(kMaxLead);
  EXPECT_EQ(clock.now(5 * kMs), 5 * kMs);
  ASSERT_TRUE(clock.on_state(100 * kMs, 1, true));
  EXPECT_EQ(clock.now(130 * kMs), 130 * kMs);
  EXPECT_EQ(clock.now(100 * kMs + kMaxLead), 100 * kMs + kMaxLead);
  EXPECT_EQ(clock.requests_future(), 0u);
  EXPECT_EQ(clock.now(100 * kMs + kHour), 100 * kMs);
  EXPECT_EQ(clock.requests_future(), 1u);
}

// The simulator restarted: once the gate has adopted the new timeline, now is on it (not the maximum
// ever seen, which would hold every trajectory back by the old flight's duration).
TEST(ServiceClock, NowFollowsANewTimeline) {
  ServiceClock clock(kMaxLead);
  std::uint64_t seq = 1;
  for (std::uint64_t t = 0; t <= 60'000 * kMs; t += 20 * kMs) clock.on_state(t, seq++, true);
  const int votes = SampleGateConfig{}.timeline_samples;
  for (int i = 0; i < votes; ++i) clock.on_state(static_cast<std::uint64_t>(i) * 20 * kMs, static_cast<std::uint64_t>(i + 1), true);
  EXPECT_EQ(clock.now(0), static_cast<std::uint64_t>(votes - 1) * 20 * kMs);
  EXPECT_EQ(clock.state_counters().timeline_changes, 1u);
}
}  // namespace
}  // namespace mavstack::trajectory
