#include "mavstack/runtime/supervisor.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "mavstack/common/clock.hpp"

namespace mavstack::runtime {
pid_t spawn_process(const std::string& executable, const std::vector<std::string>& argv, bool new_group) {
  // Everything the child needs is ready before fork: between fork and exec only async-signal-safe calls.
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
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
  for (auto& p : processes) children_.push_back(Child{std::move(p)});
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

bool Supervisor::may_restart(const Child& child) const {
  return child.process.restart == RestartPolicy::kOnFailure && child.restarts < child.process.max_restarts;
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
  } else if (may_restart(c)) {
    ++c.restarts;
    write(log::Level::kWarn,
          what + "; restart " + std::to_string(c.restarts) + " of " + std::to_string(c.process.max_restarts));
    start(c, c.process.restart_argv.empty() ? c.process.argv : c.process.restart_argv);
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
    bool reaped = false;
    for (Child& c : children_) reaped = reap(c) || reaped;
    bool all_done = true;
    for (const Child& c : children_) all_done = all_done && (c.done || c.pid < 0);
    if (all_done && (late_started_ || stopping_)) break;
    if (!reaped) clock::sleep_until_ns(clock::now_ns() + poll_ns);
  }
  return result_;
}
}  // namespace mavstack::runtime
