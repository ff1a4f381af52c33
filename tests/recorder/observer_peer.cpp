// A second observer for observer_match_test, in a process of its own (a process hosts one Cyclone DDS
// domain instance per domain id): a Recorder of imu and status until SIGTERM, or 120 s at most.
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "mavstack/recorder/recorder.hpp"
#include "peer_process.hpp"

int main(int argc, char** argv) {
  return mavstack::test::peer_main(argc, argv, "observer_peer", [](int domain, const std::atomic<bool>& stop) {
    const std::string path =
        (std::filesystem::temp_directory_path() / ("observer_peer_" + std::to_string(::getpid()) + ".mcap")).string();
    try {
      mavstack::recorder::RecorderOptions options;
      options.domain_id = domain;
      options.topics = {"imu", "status"};
      mavstack::recorder::Recorder rec(path, options);
      rec.run(stop, 120.0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "observer_peer: %s\n", e.what());
      std::filesystem::remove(path);
      return 1;
    }
    std::filesystem::remove(path);
    return 0;
  });
}
