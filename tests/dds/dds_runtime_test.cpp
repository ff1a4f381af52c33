// DDS runtime behaviour inside one test process: composition, latched trajectory for a late joiner, loud
// QoS mismatch reports. Each test uses its own domain id (tests run in parallel). The DDS-free tests of the
// dds component (topic table, deadline monitoring, decimation) are beside it, in components/dds/test.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "mavstack/builtin/builtin.hpp"
#include "mavstack/common/log.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/trajectory.h"
#include "mavstack/runtime/process.hpp"
#include "dds_test_util.hpp"

namespace mavstack {
namespace {
constexpr double kMatchTimeoutS = 15.0;  // Fast DDS discovery sometimes takes ~3 s on these machines

using test::make_participant;
using test::wait_until;

// A writer of the wrong type for a topic is refused at creation, naming both types.
TEST(Endpoints, WrongTypeForTopicIsRefused) {
  dds::Participant p = make_participant(61, "wrong_type");
  try {
    dds::Writer<msg::Trajectory> w(p, "imu");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mavstack::msg::ImuSample"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mavstack::msg::Trajectory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dds::Writer<msg::Trajectory>(p, "no_such_topic"), std::invalid_argument);
}

// A reader created after the trajectory was published still receives it (transient local, keep-last 1):
// only the newest of two trajectories, and a volatile topic does not replay old requests.
TEST(Endpoints, LateJoiningReaderGetsLatchedTrajectoryOnly) {
  dds::Participant writer_side = make_participant(62, "planner");
  dds::Writer<msg::Trajectory> writer(writer_side, "trajectory");
  dds::Writer<msg::TrajectoryRequest> request_writer(writer_side, "trajectory_request");
  for (unsigned long long id : {41ull, 42ull}) {
    msg::Trajectory t;
    t.trajectory_id(id);
    t.degree(10);
    t.segments().resize(2);
    t.segments()[1].duration_s(1.5);
    t.segments()[1].coeff_x()[3] = -0.25;
    writer.publish(t);
  }
  msg::TrajectoryRequest old_request;
  old_request.request_id(7);
  request_writer.publish(old_request);

  dds::Participant late_side = make_participant(62, "late_controller");  // joins after both were written
  std::mutex m;
  std::vector<msg::Trajectory> got;
  std::atomic<int> requests{0};
  dds::Reader<msg::Trajectory> reader(late_side, "trajectory", [&](const msg::Trajectory& t, const dds::SampleInfo&) {
    std::lock_guard<std::mutex> lock(m);
    got.push_back(t);
  });
  dds::Reader<msg::TrajectoryRequest> request_reader(
      late_side, "trajectory_request", [&](const msg::TrajectoryRequest&, const dds::SampleInfo&) { ++requests; });
  ASSERT_TRUE(reader.wait_for_matched(1, kMatchTimeoutS));
  ASSERT_TRUE(request_reader.wait_for_matched(1, kMatchTimeoutS));
  ASSERT_TRUE(wait_until([&] { std::lock_guard<std::mutex> l(m); return !got.empty(); }, kMatchTimeoutS));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // time for a wrongly replayed extra sample
  std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].trajectory_id(), 42u);
  ASSERT_EQ(got[0].segments().size(), 2u);
  EXPECT_EQ(got[0].segments()[1].duration_s(), 1.5);
  EXPECT_EQ(got[0].segments()[1].coeff_x()[3], -0.25);
  EXPECT_EQ(got[0].header().seq(), 2u);
  EXPECT_EQ(requests.load(), 0);
}

// A reader asking for more than the writer offers does not match, and both sides' settings are reported.
TEST(Endpoints, IncompatibleQosIsReportedWithBothSides) {
  std::vector<std::string> errors;
  std::mutex m;
  log::set_sink([&](log::Level level, std::string_view, std::string_view text) {
    std::lock_guard<std::mutex> lock(m);
    if (level == log::Level::kError) errors.emplace_back(text);
  });
  dds::Participant a = make_participant(63, "offers_best_effort");
  dds::Participant b = make_participant(63, "wants_reliable");
  dds::Writer<msg::ImuSample> writer(a, "imu");
  dds::EndpointOptions reliable;
  reliable.qos_profile = "latched";  // RELIABLE + TRANSIENT_LOCAL: more than 'control' offers
  dds::Reader<msg::ImuSample> reader(b, "imu", [](const msg::ImuSample&, const dds::SampleInfo&) {}, reliable);
  ASSERT_TRUE(wait_until([&] { return !a.qos_problems().empty() && !b.qos_problems().empty(); }, kMatchTimeoutS));
  log::set_sink(nullptr);
  EXPECT_EQ(writer.matched(), 0);
  EXPECT_EQ(reader.matched(), 0);
  const dds::QosProblem w = a.qos_problems().front();
  EXPECT_EQ(w.topic, "mavstack/imu");
  EXPECT_TRUE(w.policy == "RELIABILITY" || w.policy == "DURABILITY") << w.policy;
  EXPECT_NE(w.local.find("BEST_EFFORT"), std::string::npos) << w.text;
  EXPECT_NE(w.remote.find("RELIABLE"), std::string::npos) << w.text;
  const dds::QosProblem r = b.qos_problems().front();
  EXPECT_NE(r.local.find("RELIABLE"), std::string::npos) << r.text;
  EXPECT_NE(r.remote.find("BEST_EFFORT"), std::string::npos) << r.text;
  std::lock_guard<std::mutex> lock(m);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.front().find("incompatible QoS on topic 'mavstack/imu'"), std::string::npos) << errors.front();
}

// Two components composed in one process share one participant and exchange samples; an observer on
// the same domain sees exactly one remote participant.
TEST(Composition, TwoComponentsInOneProcessExchangeSamples) {
  constexpr int kDomain = 64;
  constexpr int kCount = 500;
  const std::string yaml =
      "process: {name: composed, domain_id: 64, status_period_s: 0.1}\n"
      "components:\n"
      "  - {name: src, type: demo_source, config: {rate_hz: 1000, count: 500, wait_for_readers: 1}}\n"
      "  - {name: mon, type: latency_monitor, config: {topic: imu, expect_count: 500, finish_after_idle_s: 1.0}}\n";
  const runtime::ProcessSpec spec =
      runtime::load_process_spec(config::ConfigNode::load_string(yaml, "composed.yaml"), runtime::builtin_registry());
  dds::Participant observer = make_participant(kDomain, "observer");
  std::atomic<int> status_components_mask{0};
  std::atomic<int> max_seen_participants{0};
  dds::Reader<msg::ComponentStatus> status(observer, "status", [&](const msg::ComponentStatus& s, const dds::SampleInfo&) {
    if (s.process_name() == "composed") status_components_mask |= s.component_name() == "src" ? 1 : 2;
  });
  std::atomic<bool> stop{false};
  runtime::ProcessResult result;
  std::thread host([&] { result = runtime::run_process(spec, stop); });
  std::thread watch([&] {
    for (int i = 0; i < 400 && !stop; ++i) {
      max_seen_participants = std::max(max_seen_participants.load(), observer.discovered_participants());
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
  });
  host.join();
  stop = true;
  watch.join();
  EXPECT_EQ(result.exit_code, 0);
  ASSERT_EQ(result.components.size(), 2u);
  const auto counter = [&](const std::string& name) {
    for (const auto& [k, v] : result.components[1].health.counters) {
      if (k == name) return v;
    }
    return std::uint64_t{0};
  };
  EXPECT_GE(counter("received"), static_cast<std::uint64_t>(kCount * 0.98));
  EXPECT_EQ(counter("received") + counter("lost"), static_cast<std::uint64_t>(kCount));
  EXPECT_GT(counter("latency_p50_ns"), 0u);
  EXPECT_EQ(max_seen_participants.load(), 1);
  EXPECT_TRUE(wait_until([&] { return status_components_mask.load() == 3; }, 5.0));
}
// Endpoints of one participant (components composed in one process) on a volatile topic: the reader gets
// each sample once, the writer's own object (not deserialized), called in the writer's thread before
// write() returns (no DDS copy on top), with the publish time as source timestamp, and in_local_delivery()
// says so; a reader in another participant gets the same sample through DDS with the same source
// timestamp, so latencies computed from either side agree.
TEST(Composition, LocalReadersAreCalledInTheWritersThreadOnce) {
  dds::Participant composed = make_participant(190, "composed");
  dds::Participant remote = make_participant(190, "remote");
  dds::Writer<msg::ImuSample> writer(composed, "imu");
  std::mutex m;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> local, far;  // (seq, source timestamp)
  std::atomic<int> local_in_writer_thread{0}, local_flagged{0}, far_flagged{0};
  std::atomic<const msg::ImuSample*> delivered{nullptr};
  const std::thread::id writer_thread = std::this_thread::get_id();
  dds::Reader<msg::ImuSample> local_reader(composed, "imu", [&](const msg::ImuSample& s, const dds::SampleInfo& i) {
    if (std::this_thread::get_id() == writer_thread) ++local_in_writer_thread;
    if (dds::in_local_delivery()) ++local_flagged;
    delivered = &s;
    std::lock_guard<std::mutex> lock(m);
    local.emplace_back(s.header().seq(), i.source_timestamp_ns);
  });
  dds::Reader<msg::ImuSample> remote_reader(remote, "imu", [&](const msg::ImuSample& s, const dds::SampleInfo& i) {
    if (dds::in_local_delivery()) ++far_flagged;
    std::lock_guard<std::mutex> lock(m);
    far.emplace_back(s.header().seq(), i.source_timestamp_ns);
  });
  EXPECT_FALSE(dds::in_local_delivery());
  ASSERT_TRUE(writer.wait_for_matched(2, kMatchTimeoutS));
  ASSERT_TRUE(remote_reader.wait_for_matched(1, kMatchTimeoutS));
  constexpr int kCount = 50;
  for (int i = 0; i < kCount; ++i) {
    msg::ImuSample s;
    const std::size_t seen = [&] { std::lock_guard<std::mutex> lock(m); return local.size(); }();
    writer.publish(s);
    std::lock_guard<std::mutex> lock(m);
    ASSERT_EQ(local.size(), seen + 1) << "delivered before write() returned";
    ASSERT_EQ(delivered.load(), &s) << "the writer's object itself";
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(wait_until([&] { std::lock_guard<std::mutex> l(m); return far.size() >= kCount; }, kMatchTimeoutS));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // time for a wrongly delivered DDS duplicate
  std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(local.size(), static_cast<std::size_t>(kCount));
  EXPECT_EQ(local_in_writer_thread.load(), kCount);
  EXPECT_EQ(local_flagged.load(), kCount) << "in_local_delivery() inside every local callback";
  EXPECT_EQ(far_flagged.load(), 0) << "and in no DDS listener's";
  EXPECT_FALSE(dds::in_local_delivery()) << "nor after the writes";
  EXPECT_EQ(local_reader.counters().samples, static_cast<std::uint64_t>(kCount));
  ASSERT_EQ(far.size(), static_cast<std::size_t>(kCount));
  for (int i = 0; i < kCount; ++i) {
    EXPECT_EQ(local[i].first, static_cast<std::uint64_t>(i + 1));
    EXPECT_EQ(far[i].first, local[i].first);
    EXPECT_EQ(far[i].second, local[i].second) << "sample " << i + 1;
    if (i > 0) {
      EXPECT_GT(local[i].second, local[i - 1].second);
    }
  }
}

// Each reader's reception latency is what its callback sees (reception minus source timestamp) over the
// samples from another participant; same-participant deliveries are not counted; a destroyed reader is gone.
TEST(Endpoints, ReceptionLatencyCountsTheSamplesFromOtherParticipants) {
  dds::Participant composed = make_participant(193, "composed");
  dds::Participant remote = make_participant(193, "remote");
  dds::Writer<msg::ImuSample> writer(composed, "imu");
  std::mutex m;
  std::vector<std::uint64_t> far;  // reception - source, ns, as the remote callback saw them
  std::atomic<int> local_count{0};
  dds::Reader<msg::ImuSample> local_reader(composed, "imu",
                                           [&](const msg::ImuSample&, const dds::SampleInfo&) { ++local_count; });
  auto remote_reader = std::make_unique<dds::Reader<msg::ImuSample>>(
      remote, "imu", [&](const msg::ImuSample&, const dds::SampleInfo& i) {
        std::lock_guard<std::mutex> lock(m);
        far.push_back(i.reception_timestamp_ns - i.source_timestamp_ns);
      });
  ASSERT_TRUE(writer.wait_for_matched(2, kMatchTimeoutS));
  ASSERT_TRUE(remote_reader->wait_for_matched(1, kMatchTimeoutS));
  constexpr int kCount = 200;
  for (int i = 0; i < kCount; ++i) {
    msg::ImuSample s;
    writer.publish(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(wait_until([&] { std::lock_guard<std::mutex> l(m); return far.size() >= kCount; }, kMatchTimeoutS));
  EXPECT_EQ(local_count.load(), kCount);

  const std::vector<dds::ReceptionLatency> local = composed.reception_latencies();
  ASSERT_EQ(local.size(), 1u);
  EXPECT_EQ(local[0].topic, "mavstack/imu");
  EXPECT_EQ(local[0].count, 0u) << "delivered in the writer's thread, not through DDS";

  const std::vector<dds::ReceptionLatency> got = remote.reception_latencies();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].topic, "mavstack/imu");
  std::vector<std::uint64_t> sorted;
  {
    std::lock_guard<std::mutex> lock(m);
    sorted = far;
  }
  std::sort(sorted.begin(), sorted.end());
  ASSERT_EQ(got[0].count, sorted.size());
  EXPECT_EQ(got[0].max_ns, sorted.back());
  // Nearest rank, reported as the upper edge of its 1-us bin (never above the maximum); past the
  // histogram's 5 ms range, the maximum.
  const auto rank = [&](double q) { return sorted[static_cast<std::size_t>(std::ceil(q * sorted.size())) - 1]; };
  for (const auto& [q, value] : {std::pair{0.50, got[0].p50_ns}, std::pair{0.99, got[0].p99_ns}}) {
    const std::uint64_t edge =
        rank(q) >= 5'000'000 ? sorted.back() : std::min((rank(q) / 1000 + 1) * 1000, sorted.back());
    EXPECT_EQ(value, edge) << "q = " << q;
  }

  remote_reader.reset();
  EXPECT_TRUE(remote.reception_latencies().empty());
}

// A chain composed in one participant (a -> b -> c) runs as nested calls: the last stage has answered
// before the first write() returns, and a transient-local topic still reaches a late local reader via DDS.
TEST(Composition, ChainRunsNestedAndLatchedTopicsKeepTheirHistory) {
  dds::Participant p = make_participant(191, "chain");
  dds::Writer<msg::ImuSample> first(p, "imu");
  dds::Writer<msg::ImuSample> second(p, "imu", {"/stage2", ""});
  std::atomic<std::uint64_t> last_seq{0};
  dds::Reader<msg::ImuSample> relay(p, "imu", [&](const msg::ImuSample& s, const dds::SampleInfo&) {
    msg::ImuSample copy = s;
    second.write(copy);
  });
  dds::Reader<msg::ImuSample> sink(p, "imu", [&](const msg::ImuSample& s, const dds::SampleInfo&) {
    last_seq = s.header().seq();
  }, {"/stage2", ""});
  for (std::uint64_t k = 1; k <= 20; ++k) {
    msg::ImuSample s;
    first.publish(s);
    ASSERT_EQ(last_seq.load(), k);
  }
  dds::Writer<msg::Trajectory> latched(p, "trajectory");
  msg::Trajectory t;
  t.trajectory_id(5);
  latched.publish(t);
  std::atomic<std::uint64_t> got{0};
  dds::Reader<msg::Trajectory> late(p, "trajectory", [&](const msg::Trajectory& x, const dds::SampleInfo&) {
    got = x.trajectory_id();
  });
  EXPECT_TRUE(wait_until([&] { return got.load() == 5; }, kMatchTimeoutS));
}

// A writer that stops publishing misses its deadline and so does its reader in the other participant: each
// participant's DeadlineMonitor counts both (the runtime's deadline monitoring, not the DDS QoS).
TEST(Endpoints, StoppedWriterMissesDeadlinesOnBothSides) {
  dds::Participant a = make_participant(192, "source");
  dds::Participant b = make_participant(192, "sink");
  dds::Writer<msg::ImuSample> writer(a, "imu");
  std::atomic<int> got{0};
  dds::Reader<msg::ImuSample> reader(b, "imu", [&](const msg::ImuSample&, const dds::SampleInfo&) { ++got; });
  ASSERT_TRUE(writer.wait_for_matched(1, kMatchTimeoutS));
  ASSERT_TRUE(reader.wait_for_matched(1, kMatchTimeoutS));
  for (int i = 0; i < 20 && got.load() == 0; ++i) {
    msg::ImuSample s;
    writer.publish(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_GT(got.load(), 0);
  const double deadline_s = writer.topic().deadline_s();
  ASSERT_GT(deadline_s, 0.0);
  EXPECT_TRUE(wait_until([&] { return writer.counters().deadline_misses > 0 && reader.counters().deadline_misses > 0; },
                         20 * deadline_s + 2.0));
}

}  // namespace
}  // namespace mavstack
