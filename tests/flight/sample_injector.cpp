// Second process of fly_injected_samples (check_injected.py): a hostile writer on the imu topic of a running,
// recorded flight. At the first IMU sample stamped kInjectAtNs or later, once its writer reaches the stack's
// IMU readers and the recorder, it writes a copy of that sample (same stamp and number: a duplicate) and then
// a sample stamped an hour ahead numbered as the next one (the far future), once each. It also reads pose and
// ground truth, so that the plant can wait for it as one more reader of each (plant.extra_readers). Prints
// what it did; exits 0 on SIGTERM if it injected, 3 if it never did.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>

#include "mavstack/dds/endpoint.hpp"
#include "mavstack/dds/participant.hpp"
#include "mavstack/msg/sensors.h"
#include "peer_process.hpp"

namespace {
constexpr std::uint64_t kInjectAtNs = 4'000'000'000ull;  // mid-flight (after the take-off)
constexpr std::uint64_t kHourNs = 3'600'000'000'000ull;
constexpr int kImuReaders = 4;  // estimator, rate loop, recorder, and this process's own reader
}  // namespace

int main(int argc, char** argv) {
  return mavstack::test::peer_main(argc, argv, "sample_injector", [](int domain, const std::atomic<bool>& stop) {
    using namespace mavstack;
    dds::ParticipantOptions o;
    o.domain_id = domain;
    o.name = "sample_injector";
    dds::Participant participant(o);
    dds::Writer<msg::ImuSample> writer(participant, "imu");
    std::mutex m;
    std::condition_variable cv;
    std::optional<msg::ImuSample> target;  // guarded by m
    std::atomic<std::uint64_t> seen{0};
    // Writing from the callback would deliver to this process's own reader inside its own callback: the
    // sample goes to the main thread instead.
    dds::Reader<msg::ImuSample> reader(participant, "imu", [&](const msg::ImuSample& s, const dds::SampleInfo&) {
      ++seen;
      if (s.header().stamp_ns() < kInjectAtNs || s.header().stamp_ns() >= kHourNs) return;
      std::lock_guard<std::mutex> lock(m);
      if (!target) {
        target = s;
        cv.notify_all();
      }
    });
    dds::Reader<msg::PoseMeasurement> pose(participant, "pose", [](const msg::PoseMeasurement&, const dds::SampleInfo&) {});
    dds::Reader<msg::GroundTruth> truth(participant, "ground_truth", [](const msg::GroundTruth&, const dds::SampleInfo&) {});
    std::printf("sample_injector ready\n");
    std::fflush(stdout);
    bool injected = false;
    while (!stop) {
      std::optional<msg::ImuSample> s;
      {
        std::unique_lock<std::mutex> lock(m);
        cv.wait_for(lock, std::chrono::milliseconds(10), [&] { return target.has_value(); });
        s = target;
        if (!injected && target && writer.matched() < kImuReaders) target.reset();  // not all reached yet
      }
      if (injected || !s || writer.matched() < kImuReaders) continue;
      injected = true;
      writer.write(*s);  // the same sample again, not re-numbered
      msg::ImuSample future = *s;
      future.header().stamp_ns(s->header().stamp_ns() + kHourNs);
      future.header().sample_stamp_ns(future.header().stamp_ns());
      future.header().seq(s->header().seq() + 1);
      writer.write(future);
      std::printf("injected at %llu ns: a duplicate (seq %llu) and a sample stamped +1 h\n",
                  static_cast<unsigned long long>(s->header().stamp_ns()),
                  static_cast<unsigned long long>(s->header().seq()));
      std::fflush(stdout);
    }
    std::printf("sample_injector: %llu imu samples seen, writer matched %d readers\n",
                static_cast<unsigned long long>(seen.load()), writer.matched());
    std::fflush(stdout);
    return injected ? 0 : 3;
  });
}
