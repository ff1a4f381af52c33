#pragma once
// Child processes of `mav` are `mav` again (/proc/self/exe), so a deployment never mixes builds.
#include <sys/types.h>

#include <string>
#include <vector>

#include "mavstack/runtime/supervisor.hpp"

namespace mavstack::tools {
/// This executable, as child processes run it.
inline constexpr const char* kSelfExe = "/proc/self/exe";

/// Forks and runs this executable with `argv` (argv[0] first); `new_group` puts the child in its own
/// process group (a terminal's Ctrl-C then reaches only the parent, which forwards it). Returns the pid.
inline pid_t spawn_self(const std::vector<std::string>& argv, bool new_group) {
  return runtime::spawn_process(kSelfExe, argv, new_group);
}
}  // namespace mavstack::tools
