// Every topic type crosses two processes with its catalog QoS and comes back bit-identical: this process
// writes a fully populated sample, echo_peer (a second process) writes it back on "<topic>/echo".
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "sample_fill.hpp"

namespace mavstack {
namespace {
constexpr int kDomain = 65;
constexpr double kMatchTimeoutS = 20.0;

class EchoPeer {
 public:
  EchoPeer() {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string domain = std::to_string(kDomain);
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

// The fill is deterministic per seed and differs between seeds (otherwise the round trip proves little).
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
