// Second process of the round-trip test: for every topic of the catalog, reads with the topic's QoS and
// writes each sample back unchanged on "<topic>/echo" with the same QoS. Ends on SIGTERM or after 120 s.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "peer_process.hpp"

int main(int argc, char** argv) {
  return mavstack::test::peer_main(argc, argv, "echo_peer", [](int domain, const std::atomic<bool>& stop) {
    using namespace mavstack;
    dds::ParticipantOptions o;
    o.domain_id = domain;
    o.name = "echo_peer";
    dds::Participant participant(o);
    std::vector<std::unique_ptr<dds::detail::WriterCore>> writers;
    std::vector<std::unique_ptr<dds::detail::ReaderCore>> readers;
    for (const dds::TopicInfo& t : dds::TopicCatalog::builtin().topics()) {
      const msg::TypeEntry& type = *msg::find_type(t.type);
      dds::EndpointOptions echo;
      echo.topic_suffix = "/echo";
      writers.push_back(std::make_unique<dds::detail::WriterCore>(participant, t.key, type, echo));
      dds::detail::WriterCore* w = writers.back().get();
      readers.push_back(std::make_unique<dds::detail::ReaderCore>(
          participant, t.key, type, dds::EndpointOptions{},
          [w](const void* sample, const dds::SampleInfo&) { w->write(sample); }));
    }
    std::printf("echo_peer ready: %zu topics\n", readers.size());
    std::fflush(stdout);
    for (int i = 0; i < 12000 && !stop; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    readers.clear();
    writers.clear();
    return 0;
  });
}
