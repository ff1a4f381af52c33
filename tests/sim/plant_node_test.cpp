// The plant node over DDS. Lockstep: one step per answered IMU sample, no sample skipped, and the same
// trajectory, bit for bit, as the core stepped directly with the same commands; unanswered steps are
// re-requested, then counted as timeouts while the clock goes on.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/builtin/builtin.hpp"
#include "mavstack/common/latency_stats.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/runtime/process.hpp"
#include "mavstack/sim/plant.hpp"
#include "dds_test_util.hpp"
#include "hosted_process.hpp"
#include "plant_conversions.hpp"

namespace mavstack {
namespace {
const std::string kVehicle = paths::data_file("vehicles/firefly.yaml");
const std::string kSim = paths::data_file("sim/default.yaml");
constexpr double kTimeoutS = 15.0;        // discovery, and a sample on its way, take far less
constexpr double kNoStartWindowS = 1.0;   // time given to a plant that wrongly starts

std::uint64_t counter(const runtime::ProcessResult& r, const std::string& name) {
  for (const auto& [k, v] : r.components.at(0).health.counters) {
    if (k == name) return v;
  }
  ADD_FAILURE() << "no counter " << name;
  return 0;
}

// `process_extra`: keys of `process:` (the clock), `extra`: of the plant's config.
std::string plant_yaml(int domain, const std::string& extra, const std::string& process_extra = "clock: lockstep") {
  return "process: {name: plant, domain_id: " + std::to_string(domain) + ", " + process_extra +
         "}\ncomponents:\n  - {name: plant, type: plant, config: {vehicle: " + kVehicle + ", sim_file: " + kSim + ", " +
         extra + "}}\n";
}

runtime::ProcessSpec plant_process(int domain, const std::string& extra,
                                   const std::string& process_extra = "clock: lockstep") {
  return runtime::load_process_spec(
      config::ConfigNode::load_string(plant_yaml(domain, extra, process_extra), "plant_test.yaml"),
                                    runtime::builtin_registry());
}

TEST(PlantNode, LockstepMatchesTheCoreBitForBit) {
  constexpr int kDomain = 74;
  constexpr int kSteps = 500;
  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  const allocation::AllocationSetup setup = allocation::load_allocation_file(kVehicle, &registry);
  const double n_hover = std::sqrt(setup.vehicle.mass_kg * setup.vehicle.gravity_m_s2 /
                                   (6.0 * setup.vehicle.rotor_force_constant)) * 1.02;  // climbs slowly

  dds::ParticipantOptions o;
  o.domain_id = kDomain;
  o.name = "responder";
  dds::Participant p(o);
  dds::Writer<msg::RotorCommand> commands(p, "rotor_command");
  std::mutex m;
  std::vector<std::uint64_t> imu_stamps;
  msg::GroundTruth last_truth;
  // Publish times (the DDS source timestamps) of each step's ground truth and first IMU sample.
  std::map<std::uint64_t, std::uint64_t> truth_sent, imu_sent;
  dds::Reader<msg::GroundTruth> truth(p, "ground_truth", [&](const msg::GroundTruth& g, const dds::SampleInfo& info) {
    std::lock_guard<std::mutex> lock(m);
    last_truth = g;
    truth_sent.emplace(g.header().stamp_ns(), info.source_timestamp_ns);
  });
  LatencyHistogram forward;  // IMU publish -> reception here, on the DDS clock: the first half of the loop
  dds::Reader<msg::ImuSample> imu(p, "imu", [&](const msg::ImuSample& s, const dds::SampleInfo& info) {
    {
      std::lock_guard<std::mutex> lock(m);
      imu_stamps.push_back(s.header().stamp_ns());
      imu_sent.emplace(s.header().stamp_ns(), info.source_timestamp_ns);
      forward.add(info.reception_timestamp_ns - info.source_timestamp_ns);
    }
    msg::RotorCommand c;
    c.header().stamp_ns(s.header().stamp_ns());
    c.header().sample_stamp_ns(s.header().stamp_ns());
    c.rotor_count(6);
    for (int i = 0; i < 6; ++i) c.speed_rad_s()[static_cast<std::size_t>(i)] = n_hover;
    commands.publish(c);
  });

  const runtime::ProcessSpec spec = plant_process(kDomain, "duration_s: 0.5");
  std::atomic<bool> stop{false};
  runtime::ProcessResult result;
  std::thread host([&] { result = runtime::run_process(spec, stop); });
  host.join();
  EXPECT_EQ(counter(result, "steps"), static_cast<std::uint64_t>(kSteps));
  EXPECT_EQ(counter(result, "lockstep_timeouts"), 0u);
  // Every step's IMU sample answered once (the last one maybe after the plant stopped); the loop takes
  // the hop here, the answer and the hop back: longer than the hop here alone, shorter than a timeout.
  EXPECT_GE(counter(result, "loop_latency_count"), static_cast<std::uint64_t>(kSteps));
  EXPECT_LE(counter(result, "loop_latency_count"), static_cast<std::uint64_t>(kSteps + 1));
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_GT(counter(result, "loop_latency_p50_ns"), forward.percentile_ns(0.5));
  }
  EXPECT_LE(counter(result, "loop_latency_p50_ns"), counter(result, "loop_latency_p99_ns"));
  EXPECT_LE(counter(result, "loop_latency_p99_ns"), counter(result, "loop_latency_max_ns"));
  EXPECT_LT(counter(result, "loop_latency_max_ns"), 1'000'000'000u);

  // The same run on the core: sample_initial, then kSteps steps of 1 ms with the hover command.
  sim::Plant plant(sim::make_plant_model(setup.vehicle, sim::rotors_from_geometry(*setup.geometry, setup.vehicle)),
                   sim::load_sim_file(kSim));
  sim::StepOutputs out;
  plant.sample_initial(&out);
  sim::RotorCommand hover;
  hover.armed = true;
  hover.speed_rad_s = sim::RotorVector::Constant(6, n_hover);
  for (int k = 0; k < kSteps; ++k) plant.step(1'000'000, hover, &out);
  // The last ground truth sample may still be on its way.
  EXPECT_TRUE(test::wait_until([&] {
    std::lock_guard<std::mutex> lock(m);
    return last_truth.header().stamp_ns() == plant.time_ns();
  }, kTimeoutS)) << "the last step's ground truth never arrived";
  std::lock_guard<std::mutex> lock(m);
  ASSERT_GE(imu_stamps.size(), static_cast<std::size_t>(kSteps));
  // A step whose answer was lost (e.g. before discovery completed both ways) is re-requested: its IMU
  // sample comes again. Repeats are allowed, gaps are not: every step's sample arrives, in order.
  for (std::size_t i = 1; i < imu_stamps.size(); ++i) {
    const std::uint64_t d = imu_stamps[i] - imu_stamps[i - 1];
    ASSERT_TRUE(d == 0u || d == 1'000'000u) << "IMU sample " << i << " skipped or out of order (" << d << " ns)";
  }
  EXPECT_EQ(last_truth.header().stamp_ns(), plant.time_ns());
  // The IMU sample is each step's last write: the control chain it starts never waits for the simulator's
  // own outputs.
  std::size_t compared = 0;
  for (const auto& [stamp, sent] : imu_sent) {
    const auto t = truth_sent.find(stamp);
    if (t == truth_sent.end()) continue;
    ++compared;
    EXPECT_LT(t->second, sent) << "ground truth of the step at " << stamp << " ns published after its IMU sample";
  }
  EXPECT_GE(compared, static_cast<std::size_t>(kSteps));
  EXPECT_GT(plant.state().body.p_W.z(), 0.0) << "the vehicle took off";
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(last_truth.p_W()[static_cast<std::size_t>(a)], plant.state().body.p_W[a]) << a;
    EXPECT_EQ(last_truth.v_W()[static_cast<std::size_t>(a)], plant.state().body.v_W[a]) << a;
  }
}

// Nobody answers: each step is sent again as the protocol says (runtime/lockstep.hpp: requests, final
// calls, last calls), and only after give_up_s does the plant step on, counting a timeout.
TEST(PlantNode, UnansweredLockstepStepsAreAskedForAgainThenCountedAsTimeouts) {
  constexpr int kDomain = 75;
  constexpr int kSteps = 10;
  dds::ParticipantOptions o;
  o.domain_id = kDomain;
  o.name = "silent_listener";
  dds::Participant p(o);
  std::mutex m;
  std::map<std::uint64_t, std::vector<std::pair<int, int>>> calls;  // stamp -> (attempt, call) as received
  dds::Reader<msg::ImuSample> imu(p, "imu", [&](const msg::ImuSample& s, const dds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(m);
    calls[s.header().stamp_ns()].emplace_back(s.lockstep_attempt(), s.lockstep_call());
  });
  const runtime::ProcessSpec spec = plant_process(
      kDomain, "duration_s: 0.01, discovery_timeout_s: 5",
      "clock: lockstep, lockstep: {timeout_s: 0.005, retries: 1, fallback_after_s: 0.02, give_up_s: 0.2}");
  std::atomic<bool> stop{false};
  const runtime::ProcessResult result = runtime::run_process(spec, stop);
  EXPECT_EQ(counter(result, "steps"), static_cast<std::uint64_t>(kSteps));
  EXPECT_EQ(counter(result, "lockstep_timeouts"), static_cast<std::uint64_t>(kSteps));
  EXPECT_EQ(counter(result, "lockstep_final_calls"), static_cast<std::uint64_t>(kSteps));
  EXPECT_EQ(counter(result, "lockstep_last_calls"), static_cast<std::uint64_t>(kSteps));
  // Per step at least: the request, one re-sent request, a final call, a last call.
  EXPECT_GE(counter(result, "lockstep_resends"), static_cast<std::uint64_t>(3 * kSteps));
  EXPECT_EQ(result.components.at(0).health.level, 1);
  std::lock_guard<std::mutex> lock(m);
  ASSERT_GE(calls.size(), static_cast<std::size_t>(kSteps));
  for (const auto& [stamp, seen] : calls) {
    if (stamp >= kSteps * 1000000ull) continue;  // the sample after the last step: asked for by nobody
    ASSERT_GE(seen.size(), 4u) << stamp;
    EXPECT_EQ(seen[0], std::make_pair(0, 0)) << stamp;  // first send: attempt 0, a request
    EXPECT_EQ(seen[1], std::make_pair(1, 0)) << stamp;  // the one re-sent request (retries: 1)
    EXPECT_EQ(seen[2], std::make_pair(2, 1)) << stamp;  // then final calls
    EXPECT_EQ(seen.back().second, 2) << stamp;          // and last calls until it gave up
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_EQ(seen[i].first, seen[i - 1].first + 1) << stamp;
  }
}
// The clock starts once the stack's readers matched, counted on top of the extra readers (a recorder):
// a recorder's imu and pose readers do not stand in for the estimator's.
TEST(PlantNode, ExtraReadersDoNotStandInForTheStacksReaders) {
  constexpr int kDomain = 80;
  const auto participant = [](const char* name) {
    dds::ParticipantOptions o;
    o.domain_id = kDomain;
    o.name = name;
    return dds::Participant(o);
  };
  std::atomic<int> imu_count{0};
  const auto count = [&](const msg::ImuSample&, const dds::SampleInfo&) { ++imu_count; };
  const auto ignore = [](const msg::PoseMeasurement&, const dds::SampleInfo&) {};
  dds::Participant recorder = participant("recorder");
  dds::Reader<msg::ImuSample> recorder_imu(recorder, "imu", count);
  dds::Reader<msg::PoseMeasurement> recorder_pose(recorder, "pose", ignore);
  test::HostedProcess plant(plant_yaml(kDomain, "duration_s: 0.2, wait_for_readers: 1, "
                                                   "wait_for_pose_readers: 1, extra_readers: 1, discovery_timeout_s: 60",
                                       "clock: realtime"));
  ASSERT_TRUE(recorder_imu.wait_for_matched(1, 15.0));
  dds::Participant estimator = participant("estimator");
  dds::Reader<msg::ImuSample> estimator_imu(estimator, "imu", count);
  ASSERT_TRUE(estimator_imu.wait_for_matched(1, 15.0));
  // Nothing to wait for while it rightly waits: a window in which a plant that does not wait would start.
  EXPECT_FALSE(test::wait_until([&] { return imu_count.load() > 0; }, kNoStartWindowS))
      << "started without the stack's pose reader";
  dds::Reader<msg::PoseMeasurement> estimator_pose(estimator, "pose", ignore);
  EXPECT_TRUE(test::wait_until([&] { return imu_count.load() > 0; }, kTimeoutS))
      << "did not start once every reader matched";
}

// Real time: the plant steps on the wall clock with whatever command it has (none here: disarmed, it
// stays landed), integrates the measured elapsed time and finishes at the configured simulated time.
TEST(PlantNode, RealtimeModeRunsOnTheWallClockWithoutAnswers) {
  const runtime::ProcessSpec spec = plant_process(76, "duration_s: 0.3, wait_for_readers: 0", "clock: realtime");
  std::atomic<bool> stop{false};
  const runtime::ProcessResult result = runtime::run_process(spec, stop);
  EXPECT_TRUE(result.components.at(0).health.finished);
  EXPECT_GE(counter(result, "sim_time_ms"), 300u);
  EXPECT_GT(counter(result, "steps"), 0u);
  EXPECT_LE(counter(result, "steps"), 300u);  // stalls integrate more than 1 ms in one step, never less
  EXPECT_EQ(counter(result, "lockstep_timeouts"), 0u);
}
}  // namespace
}  // namespace mavstack
