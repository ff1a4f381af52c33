// The control nodes are thin: over DDS, each answers its input with exactly what its core computes for
// the same input (the cores' math is tested beside them). One node per process spec, own domain each.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/trajectory.h"
#include "mavstack/position_control/inversion_controller.hpp"
#include "mavstack/position_control/inversion_controller_config.hpp"
#include "mavstack/rate_control/rate_controller_config.hpp"
#include "mavstack/runtime/process.hpp"
#include "dds_test_util.hpp"
#include "hosted_process.hpp"
#include "trajectory_conversions.hpp"

namespace mavstack {
namespace {
constexpr double kTimeoutS = 15.0;

using test::HostedProcess;

template <class T>
class Inbox {
 public:
  void put(const T& v) {
    std::lock_guard<std::mutex> lock(m_);
    items_.push_back(v);
    cv_.notify_all();
  }
  bool wait_for(std::size_t n, double timeout_s) {
    std::unique_lock<std::mutex> lock(m_);
    return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return items_.size() >= n; });
  }
  std::vector<T> items() {
    std::lock_guard<std::mutex> lock(m_);
    return items_;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<T> items_;
};

dds::Participant participant_on(int domain) {
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "control_nodes_test";
  return dds::Participant(o);
}

msg::VehicleState state_at(std::uint64_t stamp_ns) {
  msg::VehicleState s;
  s.header().stamp_ns(stamp_ns);
  s.header().sample_stamp_ns(stamp_ns);
  s.p_W({0.1, -0.2, 0.9});
  s.v_W({0.05, 0.0, -0.1});
  s.a_W({0.2, -0.1, 0.05});
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
  s.q_WB({q.w(), q.x(), q.y(), q.z()});
  s.status_flags(msg::STATE_OK);
  return s;
}

trajectory::StampedTrajectory straight_line(std::uint64_t start_ns) {
  trajectory::Segment seg;
  seg.duration_s = 4.0;
  seg.coefficients = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, 11);
  seg.coefficients(0, 3) = 0.02;   // x = 0.02 t^3: non-zero v, a, j at the sampled time
  seg.coefficients(2, 0) = 1.0;    // z = 1 m
  seg.coefficients(3, 1) = 0.1;    // yaw rate 0.1 rad/s
  return trajectory::StampedTrajectory{trajectory::PiecewisePolynomial({seg}), start_ns, 5, 3};
}

// position_controller answers a state with the core's command for that state and the latched trajectory.
// With the acceleration filter and the yaw integral off the law is memoryless, so every answered state
// can be checked against a fresh core, whichever states best effort delivered.
TEST(ControlNodes, PositionControllerOutputEqualsCoreOnSameInput) {
  constexpr int kDomain = 66;
  HostedProcess node("process: {name: pc, domain_id: 66, status_period_s: 0.05}\n"
                     "components: [{name: pc, type: position_controller,"
                     " config: {accel_filter_cutoff_hz: 0, yaw_ki: 0}}]\n");
  dds::Participant p = participant_on(kDomain);
  Inbox<msg::RateThrustCommand> commands;
  std::atomic<std::uint64_t> trajectories_seen{0};
  dds::Reader<msg::RateThrustCommand> reader(p, "rate_thrust_command",
                                             [&](const msg::RateThrustCommand& c, const dds::SampleInfo&) { commands.put(c); });
  Inbox<msg::ControllerReference> references;
  dds::Reader<msg::ControllerReference> reference_reader(
      p, "controller_reference", [&](const msg::ControllerReference& r, const dds::SampleInfo&) { references.put(r); });
  dds::Reader<msg::ComponentStatus> status(p, "status", [&](const msg::ComponentStatus& s, const dds::SampleInfo&) {
    for (const auto& c : s.counters()) {
      if (c.name() == "trajectories") trajectories_seen = c.value();
    }
  });
  dds::Writer<msg::Trajectory> traj_writer(p, "trajectory");
  dds::Writer<msg::VehicleState> state_writer(p, "vehicle_state");
  ASSERT_TRUE(state_writer.wait_for_matched(1, kTimeoutS));
  ASSERT_TRUE(reader.wait_for_matched(1, kTimeoutS));
  ASSERT_TRUE(reference_reader.wait_for_matched(1, kTimeoutS));

  const std::uint64_t t0 = 10'000'000'000ull;
  const trajectory::StampedTrajectory traj = straight_line(t0);
  msg::Trajectory tm = trajectory::to_msg(traj, t0);
  traj_writer.publish(tm);
  test::wait_until([&] { return trajectories_seen.load() >= 1; }, kTimeoutS);
  ASSERT_EQ(trajectories_seen.load(), 1u) << "trajectory not taken by the node";

  position_control::InversionControllerConfig config;
  config.accel_filter_cutoff_hz = 0.0;
  config.yaw_ki = 0.0;
  // States 1 ms apart from 1.5 s into the trajectory, until 20 have been answered (bounded).
  std::uint64_t stamp = t0 + 1'500'000'000ull;
  for (int i = 0; i < 2000 && commands.items().size() < 20; ++i, stamp += 1'000'000ull) {
    msg::VehicleState s = state_at(stamp);
    state_writer.publish(s);
    commands.wait_for(commands.items().size() + 1, 0.002);
  }
  const auto got = commands.items();
  ASSERT_GE(got.size(), 20u);
  for (const msg::RateThrustCommand& c : got) {
    const std::uint64_t st = c.header().stamp_ns();
    const msg::VehicleState s = state_at(st);
    position_control::InversionController core(config);
    position_control::ControllerState cs;
    cs.stamp_ns = st;
    cs.p_W = Eigen::Vector3d(s.p_W()[0], s.p_W()[1], s.p_W()[2]);
    cs.v_W = Eigen::Vector3d(s.v_W()[0], s.v_W()[1], s.v_W()[2]);
    cs.a_W = Eigen::Vector3d(s.a_W()[0], s.a_W()[1], s.a_W()[2]);
    cs.q_WB = Eigen::Quaterniond(s.q_WB()[0], s.q_WB()[1], s.q_WB()[2], s.q_WB()[3]);
    const position_control::PositionCommand want =
        core.update(cs, position_control::ActiveTrajectory{&traj.polynomial, traj.start_time_ns});
    EXPECT_EQ(c.thrust_m_s2(), want.thrust) << st;
    EXPECT_EQ(c.w_cmd_B()[0], want.w_cmd_B.x()) << st;
    EXPECT_EQ(c.w_cmd_B()[1], want.w_cmd_B.y()) << st;
    EXPECT_EQ(c.w_cmd_B()[2], want.w_cmd_B.z()) << st;
    EXPECT_EQ(c.status_flags() & (msg::CONTROL_NO_TRAJECTORY | msg::CONTROL_FALLBACK), 0u) << st;
  }
  // The published reference is the trajectory's flat state at the answered stamp, with the estimate used.
  references.wait_for(1, kTimeoutS);
  const auto refs = references.items();
  ASSERT_GE(refs.size(), 1u);
  for (const msg::ControllerReference& r : refs) {
    const std::uint64_t st = r.header().stamp_ns();
    const trajectory::FlatState f = traj.polynomial.sample(static_cast<double>(st - t0) * 1e-9);
    EXPECT_EQ(r.trajectory_id(), traj.trajectory_id);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(r.p_ref_W()[k], f.p_W[k], 1e-12) << st;
      EXPECT_NEAR(r.v_ref_W()[k], f.v_W[k], 1e-12) << st;
      EXPECT_NEAR(r.a_ref_W()[k], f.a_W[k], 1e-12) << st;
      EXPECT_NEAR(r.j_ref_W()[k], f.j_W[k], 1e-12) << st;
      EXPECT_EQ(r.p_est_W()[k], state_at(st).p_W()[k]);
    }
    EXPECT_NEAR(r.yaw_ref(), f.yaw, 1e-12);
    EXPECT_NEAR(r.yaw_rate_ref(), f.yaw_rate, 1e-12);
    EXPECT_GT(std::abs(r.j_ref_W()[0]), 0.1);  // x = 0.02 t^3: j = 0.12 m/s^3, so the check can fail
  }
}

// A rate_controller process and this test's side of its four topics, matched.
struct RateLoopRig {
  RateLoopRig(int domain, const std::string& process_yaml) : node(process_yaml), p(participant_on(domain)) {}
  bool matched() const {
    return imu_writer.wait_for_matched(1, kTimeoutS) && cmd_writer.wait_for_matched(1, kTimeoutS) &&
           state_writer.wait_for_matched(1, kTimeoutS) && reader.wait_for_matched(1, kTimeoutS);
  }
  HostedProcess node;
  dds::Participant p;
  Inbox<msg::AngularAccelThrust> outputs;
  dds::Reader<msg::AngularAccelThrust> reader{
      p, "angular_accel_thrust", [this](const msg::AngularAccelThrust& o, const dds::SampleInfo&) { outputs.put(o); }};
  dds::Writer<msg::ImuSample> imu_writer{p, "imu"};
  dds::Writer<msg::RateThrustCommand> cmd_writer{p, "rate_thrust_command"};
  dds::Writer<msg::VehicleState> state_writer{p, "vehicle_state"};  // the state a command answers
};

// rate_controller: u = K_w (w_cmd - (gyro - bias)) with the latest command; without a fresh command,
// the flagged fallback with hover thrust.
TEST(ControlNodes, RateControllerAppliesGainsToBiasCorrectedRates) {
  RateLoopRig rig(67, "process: {name: rc, domain_id: 67, clock: realtime}\n"
                      "components: [{name: rc, type: rate_controller, config: {controller: {k_w: [20, 18, 8]}}}]\n");
  ASSERT_TRUE(rig.matched());

  // No command yet: fallback, hover thrust (the default fallback_thrust, g).
  // (Best effort: resend, new stamps, until the node's side of the match delivers one.)
  msg::ImuSample imu;
  imu.gyro_B({0.5, -0.25, 1.0});
  for (int i = 0; i < 500 && rig.outputs.items().empty(); ++i) {
    imu.header().stamp_ns(900'000'000ull + static_cast<std::uint64_t>(i) * 100'000ull);
    rig.imu_writer.publish(imu);
    rig.outputs.wait_for(1, 0.01);
  }
  ASSERT_FALSE(rig.outputs.items().empty());
  EXPECT_NE(rig.outputs.items()[0].status_flags() & msg::CONTROL_FALLBACK, 0u);
  EXPECT_EQ(rig.outputs.items()[0].thrust_m_s2(), rate_control::RateControllerConfig{}.fallback_thrust);

  // The node reads the three topics on different threads and best effort may drop any sample: send
  // state, command and IMU sample together, with new stamps, until an output reflects command and bias.
  msg::VehicleState s = state_at(1'000'000'000ull);
  s.gyro_bias_B({0.125, 0.25, -0.5});
  msg::RateThrustCommand c;
  c.w_cmd_B({1.0, 2.0, -1.0});
  c.thrust_m_s2(10.5);
  bool ok = false;
  for (int i = 0; i < 300 && !ok; ++i) {
    const std::uint64_t t = 1'002'000'000ull + static_cast<std::uint64_t>(i) * 1'000'000ull;
    s.header().stamp_ns(t - 500'000ull);
    rig.state_writer.publish(s);
    c.header().stamp_ns(t - 1'000'000ull);
    rig.cmd_writer.publish(c);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    imu.header().stamp_ns(t);
    const std::size_t before = rig.outputs.items().size();
    rig.imu_writer.publish(imu);
    if (!rig.outputs.wait_for(before + 1, 0.05)) continue;
    const msg::AngularAccelThrust o = rig.outputs.items().back();
    ok = o.status_flags() == 0u && o.thrust_m_s2() == 10.5 && o.w_dot_cmd_B()[0] == 20.0 * (1.0 - 0.375);
  }
  ASSERT_TRUE(ok) << "no output with command and bias applied";
  const msg::AngularAccelThrust o = rig.outputs.items().back();
  EXPECT_EQ(o.w_dot_cmd_B()[1], 18.0 * (2.0 - (-0.25 - 0.25)));
  EXPECT_EQ(o.w_dot_cmd_B()[2], 8.0 * (-1.0 - (1.0 + 0.5)));
}

// Command trigger (lockstep): the output answers the command with the IMU sample and the state of the
// command's stamp, not with a newer sample that arrived meanwhile.
TEST(ControlNodes, RateControllerCommandTriggerUsesTheAnsweredImuSample) {
  RateLoopRig rig(70, "process: {name: rct, domain_id: 70}\n"
                      "components: [{name: rc, type: rate_controller, config: {trigger: command}}]\n");
  ASSERT_TRUE(rig.matched());
  const rate_control::RateControllerConfig defaults;
  msg::ImuSample answered, newer;
  answered.gyro_B({0.25, 0.0, 0.0});
  newer.gyro_B({-0.75, 0.0, 0.0});
  msg::RateThrustCommand c;
  c.w_cmd_B({1.0, 0.0, 0.0});
  c.thrust_m_s2(10.0);
  bool ok = false;
  for (int i = 0; i < 300 && !ok; ++i) {
    const std::uint64_t t = 1'000'000'000ull + static_cast<std::uint64_t>(i) * 1'000'000ull;
    answered.header().stamp_ns(t);
    newer.header().stamp_ns(t + 500'000ull);
    rig.imu_writer.publish(answered);
    rig.imu_writer.publish(newer);
    msg::VehicleState s = state_at(t);
    s.gyro_bias_B({0.0, 0.0, 0.0});
    rig.state_writer.publish(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    c.header().stamp_ns(t);
    const std::size_t before = rig.outputs.items().size();
    rig.cmd_writer.publish(c);
    if (!rig.outputs.wait_for(before + 1, 0.05)) continue;
    for (const auto& o : rig.outputs.items()) {
      if (o.header().stamp_ns() == t && o.status_flags() == 0u) {
        EXPECT_EQ(o.w_dot_cmd_B()[0], defaults.k_w.x() * (1.0 - 0.25));
        EXPECT_EQ(o.thrust_m_s2(), 10.0);
        ok = true;
      }
      EXPECT_NE(o.header().stamp_ns(), t + 500'000ull) << "computed on the unanswered sample";
    }
  }
  EXPECT_TRUE(ok) << "no output answering a command";
}

// Command trigger (lockstep), step 0 in the order a composed stack delivers it: state and command before
// the rate loop's IMU sample. The answer waits for the sample (an empty slot once passed for a sample
// stamped 0), and a re-sent sample gets the same answer again (the first may have been lost).
TEST(ControlNodes, RateControllerCommandTriggerWaitsForStepZerosSampleAndRepeatsItsAnswer) {
  RateLoopRig rig(72, "process: {name: rc0, domain_id: 72}\n"
                      "components: [{name: rc, type: rate_controller, config: {trigger: command}}]\n");
  ASSERT_TRUE(rig.matched());
  const rate_control::RateControllerConfig defaults;
  msg::VehicleState s = state_at(0);
  s.gyro_bias_B({0.0, 0.0, 0.0});
  msg::RateThrustCommand c;
  c.header().stamp_ns(0);
  c.w_cmd_B({1.0, 0.0, 0.0});
  c.thrust_m_s2(10.0);
  for (int i = 0; i < 20; ++i) {  // best effort: repeated until surely delivered; a repeat changes nothing
    rig.state_writer.write(s);
    rig.cmd_writer.write(c);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(rig.outputs.items().empty()) << "answered step 0 before its IMU sample arrived";
  msg::ImuSample imu;
  imu.header().stamp_ns(0);
  imu.gyro_B({0.25, 0.0, 0.0});
  rig.imu_writer.publish(imu);
  imu.lockstep_attempt(1);  // re-sends, as the plant marks them
  for (int resend = 0; resend < 50 && !rig.outputs.wait_for(1, 0.2); ++resend) rig.imu_writer.write(imu);
  ASSERT_TRUE(rig.outputs.wait_for(1, kTimeoutS));
  const msg::AngularAccelThrust first = rig.outputs.items()[0];
  EXPECT_EQ(first.header().stamp_ns(), 0u);
  EXPECT_EQ(first.status_flags(), 0u);
  EXPECT_EQ(first.w_dot_cmd_B()[0], defaults.k_w.x() * (1.0 - 0.25));
  rig.imu_writer.write(imu);  // the plant re-sends the step
  ASSERT_TRUE(rig.outputs.wait_for(2, kTimeoutS)) << "a re-sent step got no answer";
  const msg::AngularAccelThrust again = rig.outputs.items()[1];
  EXPECT_EQ(again.header().seq(), first.header().seq());
  EXPECT_EQ(again.w_dot_cmd_B(), first.w_dot_cmd_B());
  EXPECT_EQ(again.thrust_m_s2(), first.thrust_m_s2());
}

// An allocator hosted for the FireFly, and this side's reader of its rotor commands and writer of u_i.
struct AllocatorRig {
  explicit AllocatorRig(int domain)
      : node("process: {name: al, domain_id: " + std::to_string(domain) + "}\n"
             "components: [{name: al, type: allocator, config: {vehicle: " +
             paths::data_file("vehicles/firefly.yaml") + "}}]\n"),
        p(participant_on(domain)) {}
  bool matched() const { return writer.wait_for_matched(1, kTimeoutS) && reader.wait_for_matched(1, kTimeoutS); }
  HostedProcess node;
  dds::Participant p;
  Inbox<msg::RotorCommand> outputs;
  dds::Reader<msg::RotorCommand> reader{
      p, "rotor_command", [this](const msg::RotorCommand& o, const dds::SampleInfo&) { outputs.put(o); }};
  dds::Writer<msg::AngularAccelThrust> writer{p, "angular_accel_thrust"};
};

// allocator: rotor speeds equal the core's for the same u_i, reproduce u_i through Eq. 18, and a
// runtime failure set takes rotor 1 out (speed 0) and removes yaw from the attainable axes.
TEST(ControlNodes, AllocatorAllocatesAndAppliesRuntimeRotorFailure) {
  AllocatorRig rig(68);
  const std::string vehicle = paths::data_file("vehicles/firefly.yaml");
  Inbox<msg::RotorCommand>& outputs = rig.outputs;
  dds::Writer<msg::AngularAccelThrust>& writer = rig.writer;
  dds::Writer<msg::RotorFailureSet> failures(rig.p, "rotor_failures");
  ASSERT_TRUE(rig.matched());
  ASSERT_TRUE(failures.wait_for_matched(1, kTimeoutS));

  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  allocation::Allocator core = allocation::make_allocator(allocation::load_allocation_file(vehicle, &registry));
  const Eigen::Vector4d u(0.5, -0.3, 0.1, 9.81);
  msg::AngularAccelThrust m;
  m.header().stamp_ns(1000);
  m.w_dot_cmd_B({u[0], u[1], u[2]});
  m.thrust_m_s2(u[3]);
  for (int i = 0; i < 500 && outputs.items().empty(); ++i) {
    writer.publish(m);
    outputs.wait_for(1, 0.01);
  }
  ASSERT_FALSE(outputs.items().empty());
  const msg::RotorCommand got = outputs.items()[0];
  const allocation::AllocationResult want = core.allocate(u);
  ASSERT_EQ(got.rotor_count(), 6);
  allocation::RotorVector n2(6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(got.speed_rad_s()[static_cast<std::size_t>(i)], want.rotor_speeds_rad_s[i]) << i;
    n2[i] = got.speed_rad_s()[static_cast<std::size_t>(i)] * got.speed_rad_s()[static_cast<std::size_t>(i)];
  }
  EXPECT_LT((core.request_from(n2) - u).norm(), 1e-9 * u.norm());
  EXPECT_EQ(got.status_flags() & msg::CONTROL_SATURATED, 0u);
  EXPECT_EQ(got.attainable_axes(), 15u);

  msg::RotorFailureSet f;
  f.rotor_count(6);
  f.failed()[0] = true;
  failures.publish(f);
  bool failed_applied = false;
  for (int i = 0; i < 200 && !failed_applied; ++i) {
    m.header().stamp_ns(2000 + static_cast<std::uint64_t>(i));
    m.w_dot_cmd_B({0.0, 0.0, 0.0});
    const std::size_t before = outputs.items().size();
    writer.publish(m);
    if (!outputs.wait_for(before + 1, 0.05)) continue;
    failed_applied = outputs.items().back().speed_rad_s()[0] == 0.0;
  }
  ASSERT_TRUE(failed_applied) << "failure set not applied";
  const msg::RotorCommand after = outputs.items().back();
  EXPECT_EQ(after.attainable_axes() & 4u, 0u) << "yaw reported attainable with a rotor lost";
  EXPECT_EQ(after.attainable_axes() & 11u, 11u) << "roll, pitch and thrust stay attainable";
  for (int i = 1; i < 6; ++i) EXPECT_GE(after.speed_rad_s()[static_cast<std::size_t>(i)], 100.0 - 1e-9);
}

std::uint64_t counter(const runtime::ProcessResult& result, const std::string& name) {
  for (const auto& c : result.components) {
    for (const auto& [key, value] : c.health.counters) {
      if (key == name) return value;
    }
  }
  ADD_FAILURE() << "no counter " << name;
  return 0;
}

// allocator (issue 21): a NaN u_i is never flown; its step is still answered (lockstep waits for it),
// with the rotor speeds of the last accepted u_i, and counted. A sample stamped an hour ahead gets no
// answer (it would answer every step to come) and is counted too.
TEST(ControlNodes, AllocatorAnswersANanRequestWithTheLastAcceptedOne) {
  AllocatorRig rig(88);
  Inbox<msg::RotorCommand>& outputs = rig.outputs;
  dds::Writer<msg::AngularAccelThrust>& writer = rig.writer;
  ASSERT_TRUE(rig.matched());
  msg::AngularAccelThrust m;
  m.w_dot_cmd_B({0.5, -0.3, 0.1});
  m.thrust_m_s2(9.81);
  // Best effort: new stamps until one is answered.
  const auto answered = [&](std::uint64_t first_stamp) -> std::optional<msg::RotorCommand> {
    for (std::uint64_t k = 0; k < 200; ++k) {
      m.header().stamp_ns(first_stamp + k * 1'000'000ull);
      const std::size_t before = outputs.items().size();
      writer.publish(m);
      if (outputs.wait_for(before + 1, 0.05)) return outputs.items().back();
    }
    return std::nullopt;
  };
  const std::optional<msg::RotorCommand> good = answered(1'000'000'000ull);
  ASSERT_TRUE(good);
  m.thrust_m_s2(std::nan(""));
  const std::optional<msg::RotorCommand> nan = answered(2'000'000'000ull);
  ASSERT_TRUE(nan) << "a NaN request's step got no answer";
  EXPECT_GT(nan->header().stamp_ns(), good->header().stamp_ns());
  EXPECT_EQ(nan->speed_rad_s(), good->speed_rad_s());
  m.thrust_m_s2(9.81);
  m.header().stamp_ns(nan->header().stamp_ns() + 3'600'000'000'000ull);
  const std::size_t before = outputs.items().size();
  writer.publish(m);
  EXPECT_FALSE(outputs.wait_for(before + 1, 0.5)) << "a request from the far future was answered";
  const runtime::ProcessResult& result = rig.node.stop();
  EXPECT_GE(counter(result, "angular_accel_thrust_non_finite"), 1u);
  EXPECT_LE(counter(result, "angular_accel_thrust_future"), 1u);
  EXPECT_EQ(counter(result, "angular_accel_thrust_duplicate"), 0u);
}

// position_controller (issue 21): a state stamped an hour ahead is not answered (nor flown) and the states
// after it are; a trajectory starting an hour after the latest state would never begin and is ignored.
TEST(ControlNodes, PositionControllerRejectsFarFutureStateAndTrajectory) {
  constexpr int kDomain = 89;
  constexpr std::uint64_t kHour = 3'600'000'000'000ull;
  HostedProcess node("process: {name: pcf, domain_id: 89, clock: realtime, status_period_s: 0.05}\n"
                     "components: [{name: pc, type: position_controller}]\n");
  dds::Participant p = participant_on(kDomain);
  std::atomic<std::uint64_t> trajectory_future{0}, state_future{0};
  dds::Reader<msg::ComponentStatus> status(p, "status", [&](const msg::ComponentStatus& s, const dds::SampleInfo&) {
    for (const auto& c : s.counters()) {
      if (c.name() == "trajectory_future") trajectory_future = c.value();
      if (c.name() == "vehicle_state_future") state_future = c.value();
    }
  });
  Inbox<msg::RateThrustCommand> commands;
  dds::Reader<msg::RateThrustCommand> reader(p, "rate_thrust_command",
                                             [&](const msg::RateThrustCommand& c, const dds::SampleInfo&) { commands.put(c); });
  dds::Writer<msg::Trajectory> traj_writer(p, "trajectory");
  dds::Writer<msg::VehicleState> state_writer(p, "vehicle_state");
  ASSERT_TRUE(state_writer.wait_for_matched(1, kTimeoutS));
  ASSERT_TRUE(reader.wait_for_matched(1, kTimeoutS));
  ASSERT_TRUE(traj_writer.wait_for_matched(1, kTimeoutS));
  std::uint64_t stamp = 1'000'000'000ull;
  const auto answered = [&](std::uint64_t t) {
    for (const auto& c : commands.items()) {
      if (c.header().stamp_ns() == t) return true;
    }
    return false;
  };
  // Best effort: states until one is answered.
  for (int i = 0; i < 500 && commands.items().empty(); ++i, stamp += 1'000'000ull) {
    msg::VehicleState s = state_at(stamp);
    state_writer.publish(s);
    commands.wait_for(1, 0.01);
  }
  ASSERT_FALSE(commands.items().empty());
  const std::uint64_t future_stamp = stamp + kHour;
  msg::VehicleState future = state_at(future_stamp);
  for (int i = 0; i < 50 && state_future.load() == 0; ++i) {  // best effort, keep-last 1: until it was seen
    state_writer.publish(future);
    test::wait_until([&] { return state_future.load() > 0; }, 0.2);
  }
  bool later_answered = false;
  for (int i = 0; i < 500 && !later_answered; ++i) {
    stamp += 1'000'000ull;
    msg::VehicleState s = state_at(stamp);
    state_writer.publish(s);
    commands.wait_for(commands.items().size() + 1, 0.01);
    later_answered = answered(stamp);
  }
  EXPECT_TRUE(later_answered) << "the states after a far-future one were not answered";
  msg::Trajectory tm = trajectory::to_msg(straight_line(stamp + kHour), stamp);
  traj_writer.publish(tm);
  EXPECT_TRUE(test::wait_until([&] { return trajectory_future.load() >= 1; }, kTimeoutS));
  const runtime::ProcessResult& result = node.stop();
  EXPECT_FALSE(answered(future_stamp));
  EXPECT_GE(counter(result, "vehicle_state_future"), 1u);
  EXPECT_EQ(counter(result, "vehicle_state_timelines"), 0u) << "the far-future stamp was adopted";
  EXPECT_EQ(counter(result, "trajectory_future"), 1u);
  EXPECT_EQ(counter(result, "trajectories"), 0u);
}
}  // namespace
}  // namespace mavstack
