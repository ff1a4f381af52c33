// The estimator node over DDS: initializes from poses at rest, reports ok, and a ResetRequest makes it
// re-initialize (INITIALIZING, then ok again); a reset for another component name is ignored.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/status.h"
#include "hosted_process.hpp"

namespace mavstack {
namespace {
dds::Participant sensors_on(int domain) {
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "sensors";
  return dds::Participant(o);
}

TEST(EstimatorNode, InitializesAndResetsOnRequest) {
  const std::string yaml = "process: {name: est, domain_id: 77}\ncomponents:\n  - {name: ekf, type: estimator}\n";
  test::HostedProcess host(yaml);

  dds::Participant p = sensors_on(77);
  dds::Writer<msg::ImuSample> imu(p, "imu");
  dds::Writer<msg::PoseMeasurement> pose(p, "pose");
  dds::Writer<msg::ResetRequest> reset(p, "reset_request");
  std::atomic<std::uint32_t> flags{0};
  std::atomic<int> states{0};
  dds::Reader<msg::VehicleState> state(p, "vehicle_state", [&](const msg::VehicleState& s, const dds::SampleInfo&) {
    flags = s.status_flags();
    ++states;
  });
  ASSERT_TRUE(imu.wait_for_matched(1, 15.0));
  ASSERT_TRUE(pose.wait_for_matched(1, 15.0));
  ASSERT_TRUE(reset.wait_for_matched(1, 15.0));
  ASSERT_TRUE(state.wait_for_matched(1, 15.0));

  // At rest at 1 m: gravity on z_B, poses at 20 Hz; simulated time, sent a little faster than real time.
  std::uint64_t t = 0;
  const auto feed = [&](double seconds) {
    for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) {
      t += 1'000'000;
      msg::ImuSample s;
      s.header().stamp_ns(t);
      s.accel_B({0.0, 0.0, 9.81});
      imu.publish(s);
      if (t % 50'000'000 == 0) {
        msg::PoseMeasurement m;
        m.header().stamp_ns(t);
        m.p_W({0.0, 0.0, 1.0});
        m.q_WB({1.0, 0.0, 0.0, 0.0});
        pose.publish(m);
      }
      if (k % 4 == 0) std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  };
  feed(1.5);
  EXPECT_NE(flags.load() & msg::STATE_OK, 0u) << "not initialized after 1.5 s at rest";

  msg::ResetRequest other;
  other.request_id(1);
  other.component_name("someone_else");
  reset.publish(other);
  feed(0.2);
  EXPECT_NE(flags.load() & msg::STATE_OK, 0u) << "a reset for another component was taken";

  msg::ResetRequest mine;
  mine.request_id(2);
  mine.component_name("ekf");
  reset.publish(mine);
  bool reinitializing = false;
  for (int i = 0; i < 20 && !reinitializing; ++i) {
    feed(0.01);
    reinitializing = (flags.load() & msg::STATE_INITIALIZING) != 0u;
  }
  EXPECT_TRUE(reinitializing) << "no re-initialization after the reset request";
  feed(1.5);
  EXPECT_NE(flags.load() & msg::STATE_OK, 0u) << "not ok again after the reset";
  EXPECT_GT(states.load(), 1000);
}

// Lockstep: a re-sent IMU sample (the plant asks again when an answer is late) is answered with the state
// first published for it, also when a pose fused since then has changed the filter.
TEST(EstimatorNode, AnswersAResentImuSampleWithTheSameState) {
  test::HostedProcess host("process: {name: est2, domain_id: 79}\ncomponents:\n  - {name: ekf, type: estimator}\n");
  dds::Participant p = sensors_on(79);
  dds::Writer<msg::ImuSample> imu(p, "imu");
  dds::Writer<msg::PoseMeasurement> pose(p, "pose");
  std::mutex m;
  std::condition_variable cv;
  std::vector<msg::VehicleState> states;
  dds::Reader<msg::VehicleState> state(p, "vehicle_state", [&](const msg::VehicleState& s, const dds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(m);
    states.push_back(s);
    cv.notify_all();
  });
  ASSERT_TRUE(imu.wait_for_matched(1, 15.0));
  ASSERT_TRUE(pose.wait_for_matched(1, 15.0));
  ASSERT_TRUE(state.wait_for_matched(1, 15.0));
  // The states answering `stamp`, in arrival order, once there are at least n.
  const auto answers = [&](std::uint64_t stamp, std::size_t n) {
    std::unique_lock<std::mutex> lock(m);
    std::vector<msg::VehicleState> out;
    cv.wait_for(lock, std::chrono::milliseconds(200), [&] {
      out.clear();
      for (const auto& st : states) {
        if (st.header().stamp_ns() == stamp) out.push_back(st);
      }
      return out.size() >= n;
    });
    return out;
  };
  const auto send_pose = [&](std::uint64_t t, double z) {
    msg::PoseMeasurement pm;
    pm.header().stamp_ns(t);
    pm.p_W({0.0, 0.0, z});
    pm.q_WB({1.0, 0.0, 0.0, 0.0});
    pose.publish(pm);
  };
  // Lockstep by hand, at rest at 1 m, as the plant does it: each sample waits for its state (sent again
  // while the node's side of the match may still be missing); a pose every 50 ms, after the state.
  msg::ImuSample s;
  s.accel_B({0.0, 0.0, 9.81});
  std::uint64_t t = 0;
  for (int k = 1; k <= 1500; ++k) {
    t = static_cast<std::uint64_t>(k) * 1'000'000ull;
    s.header().stamp_ns(t);
    s.lockstep_attempt(0);
    imu.publish(s);
    bool answered = !answers(t, 1).empty();
    s.lockstep_attempt(1);  // a re-send, as the plant marks it
    for (int resend = 0; resend < 50 && !answered; ++resend) {
      imu.write(s);
      answered = !answers(t, 1).empty();
    }
    ASSERT_TRUE(answered) << "no state for step " << k;
    if (t % 50'000'000ull == 0) send_pose(t, 1.0);
  }
  {
    std::lock_guard<std::mutex> lock(m);
    ASSERT_NE(states.back().status_flags() & msg::STATE_OK, 0u) << "not initialized after 1.5 s at rest";
  }
  // Step k's state, then a pose stamped k 5 cm off (fused at once), then step k asked again.
  t += 1'000'000ull;
  s.header().stamp_ns(t);
  s.lockstep_attempt(0);
  imu.publish(s);
  ASSERT_EQ(answers(t, 1).size(), 1u);
  send_pose(t, 1.05);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  s.lockstep_attempt(1);
  imu.write(s);
  const std::vector<msg::VehicleState> both = answers(t, 2);
  ASSERT_EQ(both.size(), 2u) << "no answer to the re-sent sample";
  // The next step carries the pose: the filter did take it in.
  s.header().stamp_ns(t + 1'000'000ull);
  s.lockstep_attempt(0);
  imu.publish(s);
  const std::vector<msg::VehicleState> next = answers(t + 1'000'000ull, 1);
  ASSERT_EQ(next.size(), 1u);
  const msg::VehicleState& first = both[0];
  const msg::VehicleState& again = both[1];
  EXPECT_EQ(again.header().seq(), first.header().seq());
  EXPECT_EQ(again.p_W(), first.p_W());
  EXPECT_EQ(again.v_W(), first.v_W());
  EXPECT_EQ(again.q_WB(), first.q_WB());
  EXPECT_GT(next[0].p_W()[2] - first.p_W()[2], 1e-4) << "the pose was not fused";
}
}  // namespace
}  // namespace mavstack
