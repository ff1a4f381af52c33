#pragma once
#include <atomic>
#include <string>
#include <vector>

namespace mavstack::tools {
/// `mav launch DEPLOY.yaml [--host NAME] [--domain N]`: starts the deployment's processes (each a `mav run`
/// of its process file), immediate ones first, the after_discovery ones once every immediate process of
/// this host has reported on the status topic; restarts per policy; forwards SIGINT/SIGTERM; exits 0 when
/// every process ended cleanly, non-zero naming the process and its components when one failed to start
/// or died without restart (the others are then stopped). Config errors: exit 2 before anything starts.
/// `--observers N` is passed to every `mav run` (its components start once each writer has matched N readers
/// of another DDS implementation: `mav fly --record` passes 1 for its Cyclone DDS recorder); a restarted
/// process does not wait for them.
int run_launch(const std::vector<std::string>& args, const std::atomic<bool>& stop);
}  // namespace mavstack::tools
