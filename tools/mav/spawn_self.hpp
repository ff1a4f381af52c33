#pragma once
// Child processes of `mav` are `mav` again (/proc/self/exe), so a deployment never mixes builds.
#include <sys/types.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

namespace mavstack::tools {
/// Forks and runs this executable with `argv` (argv[0] first); `new_group` puts the child in its own
/// process group (a terminal's Ctrl-C then reaches only the parent, which forwards it). Returns the pid.
inline pid_t spawn_self(const std::vector<std::string>& argv, bool new_group) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (new_group) setpgid(0, 0);
    std::vector<char*> cargv;
    for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
    cargv.push_back(nullptr);
    execv("/proc/self/exe", cargv.data());
    std::perror("execv");
    _exit(127);
  }
  return pid;
}
}  // namespace mavstack::tools
