#include "mavstack/runtime/supervisor.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mavstack/common/clock.hpp"

namespace mavstack::runtime {
pid_t spawn_process(const std::string& executable, const std::vector<std::string>& argv, bool new_group) {
  // Everything the child needs is ready before fork: between fork and exec only async-signal-safe calls.
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    // Killed with the spawning thread; a parent that died before this line is no longer our parent.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    if (new_group) setpgid(0, 0);
    execv(executable.c_str(), cargv.data());
    std::perror("execv");
    _exit(127);
  }
  return pid;
}

std::string exit_text(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + std::to_string(WTERMSIG(status));
  return "ended";
}

Supervisor::Supervisor(std::vector<SupervisedProcess> processes, const SupervisorOptions& options, LogFunction log)
    : options_(options), log_(std::move(log)) {
  for (auto& p : processes) {
    Child c;
    c.process = std::move(p);
    children_.push_back(std::move(c));
  }
}

void Supervisor::reported(const std::string& name) {
  std::lock_guard<std::mutex> lock(reported_mutex_);
  reported_.insert(name);
}

void Supervisor::write(log::Level level, const std::string& text) const {
  if (log_) {
    log_(level, text);
  } else {
    log::write(level, "supervisor", text);
  }
}

void Supervisor::start(Child& child, const std::vector<std::string>& argv) {
  child.pid = spawn_process(child.process.executable, argv, true);
}

void Supervisor::stop_all(int signal) {
  for (Child& c : children_) {
    if (c.pid > 0 && !c.done) kill(c.pid, signal);
  }
}

void Supervisor::start_late_if_ready(std::uint64_t discovery_deadline_ns) {
  bool all = true;
  {
    std::lock_guard<std::mutex> lock(reported_mutex_);
    for (const Child& c : children_) {
      if (c.process.start == StartOrder::kImmediately && !c.done && reported_.count(c.process.name) == 0) all = false;
    }
  }
  if (!all && clock::now_ns() <= discovery_deadline_ns) return;
  if (!all) {
    char text[128];
    std::snprintf(text, sizeof text, "not every process reported within %.0f s; starting the rest",
                  options_.discovery_timeout_s);
    write(log::Level::kWarn, text);
  }
  for (Child& c : children_) {
    if (c.process.start == StartOrder::kAfterDiscovery) start(c, c.process.argv);
  }
  late_started_ = true;
}

bool Supervisor::may_restart(Child& child, int wait_status, std::uint64_t now_ns) const {
  if (child.process.restart != RestartPolicy::kOnFailure) return false;
  if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 2) return false;
  const auto window_ns = static_cast<std::uint64_t>(std::max(child.process.restart_window_s, 0.0) * 1e9);
  auto& f = child.failed_ns;
  f.erase(std::remove_if(f.begin(), f.end(), [&](std::uint64_t t) { return now_ns - t > window_ns; }), f.end());
  return static_cast<int>(f.size()) < child.process.max_restarts;
}

void Supervisor::start_due_restarts(std::uint64_t now_ns) {
  for (Child& c : children_) {
    if (c.restart_at_ns == 0 || c.done || now_ns < c.restart_at_ns) continue;
    c.restart_at_ns = 0;
    start(c, c.process.restart_argv.empty() ? c.process.argv : c.process.restart_argv);
  }
}

bool Supervisor::reap(Child& c) {
  if (c.pid <= 0 || c.done) return false;
  int status = 0;
  if (waitpid(c.pid, &status, WNOHANG) != c.pid) return false;
  const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const std::string what = c.process.label + " " + exit_text(status);
  if (clean || stopping_) {
    c.done = true;
    write(log::Level::kInfo, what);
  } else if (const std::uint64_t now = clock::now_ns(); may_restart(c, status, now)) {
    ++c.restarts;
    c.failed_ns.push_back(now);
    const double backoff = std::min(c.process.restart_backoff_s * std::ldexp(1.0, static_cast<int>(c.failed_ns.size()) - 1),
                                    c.process.restart_backoff_max_s);
    char text[64];
    std::snprintf(text, sizeof text, " in %.3g s", backoff);
    write(log::Level::kWarn, what + "; restart " + std::to_string(c.failed_ns.size()) + " of " +
                                 std::to_string(c.process.max_restarts) + text);
    c.pid = -1;
    c.restart_at_ns = now + static_cast<std::uint64_t>(std::max(backoff, 0.0) * 1e9) + 1;
  } else {
    c.done = true;
    result_.failure = what;
    result_.exit_code = 1;
    write(log::Level::kError, what + "; stopping the deployment");
    stopping_ = true;
    stop_all(SIGTERM);
  }
  return true;
}

SupervisorResult Supervisor::run(const std::atomic<bool>& stop) {
  for (Child& c : children_) {
    if (c.process.start == StartOrder::kImmediately) start(c, c.process.argv);
  }
  const std::uint64_t discovery_deadline_ns =
      clock::now_ns() + static_cast<std::uint64_t>(options_.discovery_timeout_s * 1e9);
  const auto poll_ns = static_cast<std::uint64_t>(options_.poll_period_s * 1e9);
  while (true) {
    if (stop.load() && !stopping_) {
      stopping_ = true;
      write(log::Level::kInfo, "stopping");
      stop_all(SIGTERM);
    }
    if (!late_started_ && !stopping_) start_late_if_ready(discovery_deadline_ns);
    if (stopping_) {
      for (Child& c : children_) {
        if (c.restart_at_ns != 0) c.done = true;  // a pending restart is called off
      }
    } else {
      start_due_restarts(clock::now_ns());
    }
    bool reaped = false;
    for (Child& c : children_) reaped = reap(c) || reaped;
    bool all_done = true;
    for (const Child& c : children_) all_done = all_done && (c.done || (c.pid < 0 && c.restart_at_ns == 0));
    if (all_done && (late_started_ || stopping_)) break;
    if (!reaped) {
      std::uint64_t wake = clock::now_ns() + poll_ns;
      for (const Child& c : children_) {
        if (c.restart_at_ns != 0 && !c.done) wake = std::min(wake, c.restart_at_ns);
      }
      clock::sleep_until_ns(wake);
    }
  }
  return result_;
}
}  // namespace mavstack::runtime
