// A second observer for observer_match_test, in a process of its own (a process hosts one Cyclone DDS
// domain instance per domain id): a Recorder of imu and status until SIGTERM, or 120 s at most.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "mavstack/recorder/recorder.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: observer_peer DOMAIN\n");
    return 2;
  }
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("observer_peer_" + std::to_string(::getpid()) + ".mcap")).string();
  try {
    mavstack::recorder::RecorderOptions options;
    options.domain_id = std::atoi(argv[1]);
    options.topics = {"imu", "status"};
    mavstack::recorder::Recorder rec(path, options);
    rec.run(g_stop, 120.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "observer_peer: %s\n", e.what());
    std::filesystem::remove(path);
    return 1;
  }
  std::filesystem::remove(path);
  return 0;
}
