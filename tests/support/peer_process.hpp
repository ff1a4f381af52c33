#pragma once
// For tests that need a second process: `NAME DOMAIN` on the command line, SIGTERM/SIGINT to stop.
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace mavstack::test {
inline std::atomic<bool> g_peer_stop{false};

/// Runs `body(domain, stop)` with the domain from argv[1]; stop turns true on SIGTERM or SIGINT.
/// Returns what body returns, 2 on bad usage.
inline int peer_main(int argc, char** argv, const char* name,
                     const std::function<int(int domain, const std::atomic<bool>& stop)>& body) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DOMAIN\n", name);
    return 2;
  }
  signal(SIGTERM, [](int) { g_peer_stop = true; });
  signal(SIGINT, [](int) { g_peer_stop = true; });
  return body(std::atoi(argv[1]), g_peer_stop);
}
}  // namespace mavstack::test
