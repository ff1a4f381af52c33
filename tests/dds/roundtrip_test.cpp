// Every topic type crosses two processes with its catalog QoS and comes back bit-identical: this process
// writes a fully populated sample, echo_peer (a second process) writes it back on "<topic>/echo".
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "dds_test_util.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/msg/sensors.h"
#include "sample_fill.hpp"

namespace mavstack {
namespace {
constexpr int kDomain = 65;
constexpr int kMixedDomain = 197;
constexpr double kMatchTimeoutS = 20.0;

using test::wait_until;

class EchoPeer {
 public:
  explicit EchoPeer(int domain_id = kDomain) {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string domain = std::to_string(domain_id);
      execl(MAVSTACK_ECHO_PEER, MAVSTACK_ECHO_PEER, domain.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~EchoPeer() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }

 private:
  pid_t pid_{-1};
};

TEST(RoundTrip, EveryTopicTypeCrossesTwoProcessesWithItsQos) {
  EchoPeer peer;
  dds::ParticipantOptions o;
  o.domain_id = kDomain;
  o.name = "roundtrip_test";
  dds::Participant participant(o);
  std::uint64_t seed = 1;
  int checked = 0;
  for (const dds::TopicInfo& topic : dds::TopicCatalog::builtin().topics()) {
    SCOPED_TRACE("topic " + topic.key);
    const msg::TypeEntry& type = *msg::find_type(topic.type);
    std::mutex m;
    std::condition_variable cv;
    std::vector<std::uint8_t> echoed;
    dds::EndpointOptions echo;
    echo.topic_suffix = "/echo";
    dds::detail::ReaderCore reader(participant, topic.key, type, echo, [&](const void* s, const dds::SampleInfo&) {
      std::lock_guard<std::mutex> lock(m);
      if (echoed.empty()) echoed = test::cdr_bytes(type, s);
      cv.notify_all();
    });
    dds::detail::WriterCore writer(participant, topic.key, type, {});
    ASSERT_TRUE(writer.wait_for_matched(1, kMatchTimeoutS));
    ASSERT_TRUE(reader.wait_for_matched(1, kMatchTimeoutS));

    test::AnySample sample(type);
    test::fill_sample(type, sample.get(), seed++);
    const std::vector<std::uint8_t> sent = test::cdr_bytes(type, sample.get());
    // Best-effort topics may drop a sample: resend until the echo arrives, bounded.
    bool got = false;
    for (int attempt = 0; attempt < 100 && !got; ++attempt) {
      ASSERT_TRUE(writer.write(sample.get()));
      std::unique_lock<std::mutex> lock(m);
      got = cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return !echoed.empty(); });
    }
    ASSERT_TRUE(got) << "no echo";
    std::lock_guard<std::mutex> lock(m);
    EXPECT_EQ(echoed, sent) << "sample changed on the way";
    EXPECT_GT(sent.size(), 4u + 24u);  // more than encapsulation + header: fields are populated
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(dds::TopicCatalog::builtin().topics().size()));
}

// Readers of one topic in one participant agree on data sharing (reader_core.cpp; the composed flight
// fly_injected_samples_composed is the case that aborted): a reader in write order (no data sharing) created
// after a data-sharing one has the first recreated without it, and both then get another process's samples.
TEST(RoundTrip, AReaderRecreatedWithoutDataSharingKeepsReceiving) {
  EchoPeer peer(kMixedDomain);
  dds::ParticipantOptions o;
  o.domain_id = kMixedDomain;
  o.name = "roundtrip_test";
  dds::Participant participant(o);
  const msg::TypeEntry& type = *msg::find_type(dds::TopicCatalog::builtin().find("imu")->type);
  std::mutex m;
  std::condition_variable cv;
  int got[2] = {0, 0};
  dds::EndpointOptions shared, ordered;
  shared.topic_suffix = ordered.topic_suffix = "/echo";
  ordered.in_write_order = true;
  auto count = [&](int i) {
    return [&, i](const void*, const dds::SampleInfo&) {
      std::lock_guard<std::mutex> lock(m);
      ++got[i];
      cv.notify_all();
    };
  };
  dds::detail::ReaderCore first(participant, "imu", type, shared, count(0));
  dds::detail::ReaderCore second(participant, "imu", type, ordered, count(1));
  dds::detail::WriterCore writer(participant, "imu", type, {});
  ASSERT_TRUE(writer.wait_for_matched(1, kMatchTimeoutS));
  ASSERT_TRUE(first.wait_for_matched(1, kMatchTimeoutS));
  ASSERT_TRUE(second.wait_for_matched(1, kMatchTimeoutS));
  test::AnySample sample(type);
  test::fill_sample(type, sample.get(), 7);
  bool both = false;
  for (int attempt = 0; attempt < 200 && !both; ++attempt) {  // best effort: resend, bounded
    ASSERT_TRUE(writer.write(sample.get()));
    std::unique_lock<std::mutex> lock(m);
    both = cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return got[0] >= 10 && got[1] >= 10; });
  }
  std::lock_guard<std::mutex> lock(m);
  EXPECT_TRUE(both) << "echoes: first reader " << got[0] << ", second " << got[1] << " (10 each expected)";
}

// The fill is deterministic per seed and differs between seeds (otherwise the round trip proves little).
// A reader with listener_below_process_priority gets another process's samples one SCHED_FIFO priority
// below its own process's (which its DDS threads inherited), from the first on and never lower; a reader
// without it keeps the process's priority, and a writer of its own participant delivering to it in the
// writer's thread keeps its own. (Across participants of one process Fast DDS delivers in the writer's
// thread too, so the samples come from echo_peer.)
TEST(ListenerPriority, AReaderWithTheOptionRunsOneBelowTheProcess) {
  constexpr int kPriorityDomain = 194;
  constexpr int kProcessPriority = 10;
  constexpr int kCount = 5;
  struct Call {
    bool in_writer_thread;
    int priority;  // -1: not SCHED_FIFO
  };
  std::mutex m;
  std::vector<Call> lowered_calls, plain_calls;
  bool fifo_allowed = false;
  int writer_priority_after = -1;
  std::thread::id writer_thread;
  const auto call = [&] {
    int policy = 0;
    sched_param p{};
    pthread_getschedparam(pthread_self(), &policy, &p);
    return Call{std::this_thread::get_id() == writer_thread, policy == SCHED_FIFO ? p.sched_priority : -1};
  };
  const auto count = [&](const std::vector<Call>& calls, bool in_writer_thread) {
    std::lock_guard<std::mutex> lock(m);
    return std::count_if(calls.begin(), calls.end(), [&](const Call& c) { return c.in_writer_thread == in_writer_thread; });
  };
  EchoPeer peer(kPriorityDomain);  // forked before any thread runs at SCHED_FIFO: it keeps normal scheduling
  std::thread([&] {
    sched_param p{};
    p.sched_priority = kProcessPriority;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) != 0) return;  // no CAP_SYS_NICE
    fifo_allowed = true;
    writer_thread = std::this_thread::get_id();
    // Created at the process's priority: their DDS threads inherit it, as after scheduling::apply_scheduling.
    dds::Participant process = test::make_participant(kPriorityDomain, "process");
    dds::Participant other = test::make_participant(kPriorityDomain, "other");
    dds::EndpointOptions below;
    below.topic_suffix = "/echo";
    below.listener_below_process_priority = true;
    dds::Reader<msg::PoseMeasurement> lowered(process, "pose", [&](const msg::PoseMeasurement&, const dds::SampleInfo&) {
      const Call c = call();
      std::lock_guard<std::mutex> lock(m);
      lowered_calls.push_back(c);
    }, below);
    dds::Reader<msg::PoseMeasurement> plain(other, "pose", [&](const msg::PoseMeasurement&, const dds::SampleInfo&) {
      const Call c = call();
      std::lock_guard<std::mutex> lock(m);
      plain_calls.push_back(c);
    }, dds::EndpointOptions{"/echo", ""});
    dds::Writer<msg::PoseMeasurement> to_peer(process, "pose");
    dds::Writer<msg::PoseMeasurement> local(process, "pose", dds::EndpointOptions{"/echo", ""});
    ASSERT_TRUE(to_peer.wait_for_matched(1, kMatchTimeoutS));
    ASSERT_TRUE(lowered.wait_for_matched(2, kMatchTimeoutS));  // echo_peer's writer and `local`
    ASSERT_TRUE(plain.wait_for_matched(2, kMatchTimeoutS));
    for (int i = 0; i < kCount; ++i) {  // best effort: re-sent until its echo is there
      msg::PoseMeasurement s;
      ASSERT_TRUE(wait_until([&] { to_peer.publish(s); return count(lowered_calls, false) > i; }, kMatchTimeoutS));
      local.publish(s);
      ASSERT_EQ(count(lowered_calls, true), i + 1) << "delivered in the writer's thread before write() returned";
    }
    ASSERT_TRUE(wait_until([&] { return count(plain_calls, false) >= kCount; }, kMatchTimeoutS));
    int policy = 0;
    pthread_getschedparam(pthread_self(), &policy, &p);
    writer_priority_after = policy == SCHED_FIFO ? p.sched_priority : -1;
  }).join();
  if (!fifo_allowed) GTEST_SKIP() << "SCHED_FIFO not permitted here";
  std::lock_guard<std::mutex> lock(m);
  ASSERT_FALSE(lowered_calls.empty());
  for (const Call& c : lowered_calls) {
    if (c.in_writer_thread) {
      EXPECT_EQ(c.priority, kProcessPriority) << "a local delivery runs at the writer's priority";
    } else {
      EXPECT_EQ(c.priority, kProcessPriority - 1) << "every sample from DDS one below the process, none lower";
    }
  }
  for (const Call& c : plain_calls) EXPECT_EQ(c.priority, kProcessPriority) << "a reader without the option";
  EXPECT_EQ(writer_priority_after, kProcessPriority) << "the writer's thread keeps its priority";
}

TEST(SampleFill, DeterministicAndSeedDependent) {
  for (const msg::TypeEntry& type : msg::type_table()) {
    test::AnySample a(type), b(type), c(type);
    test::fill_sample(type, a.get(), 7);
    test::fill_sample(type, b.get(), 7);
    test::fill_sample(type, c.get(), 8);
    EXPECT_EQ(test::cdr_bytes(type, a.get()), test::cdr_bytes(type, b.get())) << type.name;
    EXPECT_NE(test::cdr_bytes(type, a.get()), test::cdr_bytes(type, c.get())) << type.name;
  }
}
}  // namespace
}  // namespace mavstack
