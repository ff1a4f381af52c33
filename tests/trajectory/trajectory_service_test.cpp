// The trajectory service over DDS: an accepted request is published (latched) exactly as the planner
// plans it; every bad request gets a rejection that says why, and the active trajectory is untouched.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/trajectory.h"
#include "dds_test_util.hpp"
#include "hosted_process.hpp"
#include "mavstack/runtime/process.hpp"
#include "mavstack/trajectory/trajectory_request.hpp"
#include "trajectory_conversions.hpp"
#include "trajectory_service_conversions.hpp"

namespace mavstack {
namespace {
constexpr int kDomain = 69;
constexpr double kTimeoutS = 20.0;

msg::Waypoint waypoint(double x, double y, double z) {
  msg::Waypoint w;
  w.p_W({x, y, z});
  return w;
}

msg::TrajectoryRequest diagonal(std::uint64_t id) {
  msg::TrajectoryRequest r;
  r.header().stamp_ns(5'000'000'000ull);
  r.request_id(id);
  r.waypoints().push_back(waypoint(0, 0, 1));
  r.waypoints().push_back(waypoint(2.1213, 2.1213, 1));
  r.optimize(msg::OPTIMIZE_JERK);
  r.v_max(2.0);
  r.a_max(2.5);
  return r;
}

class Replies {
 public:
  void put(const msg::TrajectoryReply& r) {
    std::lock_guard<std::mutex> lock(m_);
    replies_[r.request_id()] = r;
    cv_.notify_all();
  }
  std::optional<msg::TrajectoryReply> wait(std::uint64_t id) {
    std::unique_lock<std::mutex> lock(m_);
    if (!cv_.wait_for(lock, std::chrono::duration<double>(kTimeoutS), [&] { return replies_.count(id) != 0; })) {
      return std::nullopt;
    }
    return replies_[id];
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::map<std::uint64_t, msg::TrajectoryReply> replies_;
};

TEST(TrajectoryService, AcceptsPlansAndRejectsBadRequestsKeepingTheActiveTrajectory) {
  const std::string yaml =
      "process: {name: ts, domain_id: 69}\n"
      "components:\n"
      "  - {name: ts, type: trajectory_service, config: {max_segments: 50, geofence: {min: [-10, -10, 0], max: [10, 10, 5]}}}\n";
  test::HostedProcess host(yaml);

  dds::ParticipantOptions o;
  o.domain_id = kDomain;
  o.name = "ground_station";
  {
    dds::Participant p(o);
    Replies replies;
    std::mutex tm;
    std::vector<msg::Trajectory> trajectories;
    dds::Reader<msg::TrajectoryReply> reply_reader(p, "trajectory_reply",
                                                   [&](const msg::TrajectoryReply& r, const dds::SampleInfo&) { replies.put(r); });
    dds::Reader<msg::Trajectory> traj_reader(p, "trajectory", [&](const msg::Trajectory& t, const dds::SampleInfo&) {
      std::lock_guard<std::mutex> lock(tm);
      trajectories.push_back(t);
    });
    dds::Writer<msg::TrajectoryRequest> requests(p, "trajectory_request");
    ASSERT_TRUE(requests.wait_for_matched(1, kTimeoutS));
    ASSERT_TRUE(reply_reader.wait_for_matched(1, kTimeoutS));
    ASSERT_TRUE(traj_reader.wait_for_matched(1, kTimeoutS));

    // Accepted: the published trajectory is the planner's, to the bit.
    msg::TrajectoryRequest good = diagonal(1);
    requests.publish(good);
    const auto reply = replies.wait(1);
    ASSERT_TRUE(reply.has_value());
    ASSERT_TRUE(reply->accepted()) << reply->reason().to_string();
    EXPECT_EQ(reply->trajectory_id(), 1u);
    const auto local_request = trajectory::to_core(good, std::nullopt);
    trajectory::TrajectoryServiceConfig config;
    config.max_segments = 50;
    config.geofence_min_W = Eigen::Vector3d(-10, -10, 0);
    config.geofence_max_W = Eigen::Vector3d(10, 10, 5);
    const trajectory::PlanOutcome local =
        trajectory::plan_trajectory(std::get<trajectory::TrajectoryRequest>(local_request), config);
    ASSERT_TRUE(local.plan.has_value());
    EXPECT_DOUBLE_EQ(reply->total_duration_s(), local.plan->trajectory.duration());
    test::wait_until([&] { std::lock_guard<std::mutex> lock(tm); return !trajectories.empty(); }, kTimeoutS);
    {
      std::lock_guard<std::mutex> lock(tm);
      ASSERT_EQ(trajectories.size(), 1u);
      const trajectory::StampedTrajectory got = trajectory::to_core(trajectories[0]);
      EXPECT_EQ(got.trajectory_id, 1u);
      EXPECT_EQ(got.request_id, 1u);
      EXPECT_EQ(got.start_time_ns, good.header().stamp_ns());
      for (double t = 0.0; t <= local.plan->trajectory.duration(); t += 0.01) {
        EXPECT_EQ(got.polynomial.sample(t).p_W, local.plan->trajectory.sample(t).p_W) << t;
      }
    }

    // Rejected, each with its reason; nothing new is published.
    struct Bad {
      const char* what;
      msg::TrajectoryRequest request;
      const char* reason_contains;
    };
    std::vector<Bad> bad;
    {
      msg::TrajectoryRequest r = diagonal(10);
      r.waypoints().pop_back();
      bad.push_back({"one waypoint", r, "waypoints"});
    }
    {
      msg::TrajectoryRequest r = diagonal(11);
      r.waypoints()[1].p_W()[0] = std::nan("");
      bad.push_back({"NaN", r, "waypoints[1]"});
    }
    {
      msg::TrajectoryRequest r = diagonal(12);
      r.waypoints()[1].p_W()[2] = 7.0;
      bad.push_back({"outside the geofence", r, "geofence"});
    }
    {
      msg::TrajectoryRequest r = diagonal(13);
      r.waypoints().push_back(r.waypoints()[1]);
      bad.push_back({"repeated waypoint", r, "waypoints[2]"});
    }
    {
      msg::TrajectoryRequest r = diagonal(14);
      r.degree(5);
      bad.push_back({"degree too low", r, "degree"});
    }
    {
      msg::TrajectoryRequest r = diagonal(15);
      r.a_max(-1.0);
      bad.push_back({"negative limit", r, "limits.acceleration"});
    }
    {
      msg::TrajectoryRequest r = diagonal(16);
      r.start_from_current(true);
      bad.push_back({"no state for start_from_current", r, "start_from_current"});
    }
    {
      msg::TrajectoryRequest r = diagonal(17);
      r.segment_times().push_back(0.0);
      bad.push_back({"zero duration", r, "segment_times"});
    }
    for (Bad& b : bad) {
      requests.publish(b.request);
      const auto r = replies.wait(b.request.request_id());
      ASSERT_TRUE(r.has_value()) << b.what;
      EXPECT_FALSE(r->accepted()) << b.what;
      EXPECT_EQ(r->trajectory_id(), 0u) << b.what;
      const std::string reason = r->reason().to_string();
      EXPECT_NE(reason.find(b.reason_contains), std::string::npos) << b.what << ": " << reason;
    }
    std::lock_guard<std::mutex> lock(tm);
    EXPECT_EQ(trajectories.size(), 1u) << "a rejected request published a trajectory";
  }
  // A controller joining now still gets trajectory 1.
  {
    o.name = "late_controller";
    dds::Participant late(o);
    std::atomic<std::uint64_t> id{0};
    dds::Reader<msg::Trajectory> reader(late, "trajectory",
                                        [&](const msg::Trajectory& t, const dds::SampleInfo&) { id = t.trajectory_id(); });
    test::wait_until([&] { return id.load() != 0; }, kTimeoutS);
    EXPECT_EQ(id.load(), 1u);
  }
}
}  // namespace
}  // namespace mavstack
