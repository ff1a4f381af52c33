// An observer of another DDS implementation (the Cyclone DDS recorder) as the stack's writers see it: a
// Fast DDS writer counts it by the vendor id of the reader's GUID, and a process started with
// `observers: N` starts its components only once each of its writers has matched N of them, so that a
// recording can hold every sample from the first. Each test has its own domain id.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "mavstack/builtin/builtin.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/recorder/recorder.hpp"
#include "mavstack/runtime/process.hpp"
#include "dds_test_util.hpp"

namespace mavstack {
namespace {
constexpr double kMatchTimeoutS = 20.0;  // Fast DDS <-> Cyclone discovery: usually < 1 s, sometimes ~1 s more

using test::make_participant;
using test::wait_until;

std::string temp_mcap(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".mcap")).string();
}

std::uint64_t recorded(const std::vector<recorder::TopicCount>& counts, const std::string& key) {
  for (const auto& c : counts) {
    if (c.topic == key) return c.messages;
  }
  return 0;
}

TEST(ObserverMatch, AWriterCountsTheCycloneRecorderButNotAFastDdsReader) {
  constexpr int kDomain = 86;
  dds::Participant stack = make_participant(kDomain, "stack");
  dds::Writer<msg::ImuSample> imu(stack, "imu");
  dds::Writer<msg::ImuSample> echo(stack, "imu", dds::EndpointOptions{"/echo", ""});  // not a catalog name
  dds::Participant peer = make_participant(kDomain, "peer");
  dds::Reader<msg::ImuSample> fast_dds_reader(peer, "imu", [](const msg::ImuSample&, const dds::SampleInfo&) {});
  ASSERT_TRUE(imu.wait_for_matched(1, kMatchTimeoutS));
  EXPECT_EQ(stack.writers_short_of_foreign_readers(1), std::vector<std::string>{"mavstack/imu"});
  EXPECT_EQ(stack.wait_for_foreign_readers(1, 0.2), std::vector<std::string>{"mavstack/imu"});  // times out

  const std::string path = temp_mcap("observer_match");
  {
    recorder::RecorderOptions options;
    options.domain_id = kDomain;
    options.topics = {"imu"};
    recorder::Recorder rec(path, options);
    rec.start();
    EXPECT_TRUE(stack.wait_for_foreign_readers(1, kMatchTimeoutS).empty());
    EXPECT_EQ(imu.matched(), 2);  // the Fast DDS reader and the recorder
    EXPECT_EQ(stack.writers_short_of_foreign_readers(2), std::vector<std::string>{"mavstack/imu"});
    rec.stop();  // deletes its participant: the writer unmatches it
    EXPECT_TRUE(wait_until([&] { return !stack.writers_short_of_foreign_readers(1).empty(); }, kMatchTimeoutS));
  }
  std::filesystem::remove(path);
}

// A second observer (observer_peer) in a process of its own, started at construction, stopped and reaped
// at destruction.
class ObserverPeer {
 public:
  explicit ObserverPeer(int domain_id) {
    const std::string domain = std::to_string(domain_id);  // before fork(): the child only calls exec
    pid_ = fork();
    if (pid_ == 0) {
      execl(MAVSTACK_OBSERVER_PEER, MAVSTACK_OBSERVER_PEER, domain.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~ObserverPeer() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  ObserverPeer(const ObserverPeer&) = delete;
  ObserverPeer& operator=(const ObserverPeer&) = delete;

 private:
  pid_t pid_{-1};
};

// The process gate keeps every sample of the process from going out before its writers have matched the
// observers. A sample reaches the recorder only once the recorder has matched the writer too, which the
// gate cannot see and which can come later: the writer's announcement leaves only once its participant has
// discovered the recorder's, so on a loaded machine the first samples went to a recorder that did not know
// their writer yet, and were dropped. Here the process waits for two observers, and the second one
// (observer_peer) starts only once the recorder has matched every writer of the process: when the gate
// opens, both sides of the recorder's match are done.
TEST(ObserverMatch, AProcessWithAnObserverStartsOnceItsWritersMatchedIt) {
  constexpr int kDomain = 87;
  constexpr int kCount = 300;
  // The source publishes from its start on, without waiting for readers: only the process's gate keeps
  // its first samples from going out before the observers are matched.
  const std::string yaml =
      "process: {name: observed, domain_id: 87, status_period_s: 0.1}\n"
      "components:\n"
      "  - {name: src, type: demo_source, config: {rate_hz: 1000, count: 300, wait_for_readers: 0}}\n";
  runtime::ProcessSpec spec =
      runtime::load_process_spec(config::ConfigNode::load_string(yaml, "observed.yaml"), runtime::builtin_registry());
  spec.observers = 2;
  const std::string path = temp_mcap("observer_gate");
  recorder::RecorderOptions options;
  options.domain_id = kDomain;
  options.topics = {"imu", "status"};
  recorder::Recorder rec(path, options);
  rec.start();  // before the process, as `mav fly --record` does
  std::atomic<bool> stop{false};
  runtime::ProcessResult result;
  std::thread host([&] { result = runtime::run_process(spec, stop); });
  // Within the gate's 10 s: the process waits for observer_peer, which is not there yet.
  EXPECT_TRUE(rec.wait_for_writers({"imu", "status"}, kMatchTimeoutS)) << "the recorder did not match the writers";
  {
    ObserverPeer second(kDomain);  // the gate opens once the writers have matched it too
    host.join();                   // the source finishes after kCount samples
  }
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_TRUE(wait_until([&] { return recorded(rec.counts(), "imu") >= kCount && recorded(rec.counts(), "status") >= 2; },
                         kMatchTimeoutS));
  rec.stop();
  EXPECT_EQ(recorded(rec.counts(), "imu"), static_cast<std::uint64_t>(kCount));
  EXPECT_GE(recorded(rec.counts(), "status"), 2u);  // the first heartbeat and the final one
  std::filesystem::remove(path);
}
}  // namespace
}  // namespace mavstack
