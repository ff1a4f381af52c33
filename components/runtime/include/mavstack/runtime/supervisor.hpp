#pragma once
// The supervisor of a deployment's processes (`mav launch`): start order, restart policy, stop. POSIX
// processes only, no DDS: whoever reads the status topic tells it which process has reported.
#include <sys/types.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "mavstack/common/log.hpp"
#include "mavstack/runtime/deployment.hpp"

namespace mavstack::runtime {
/// Forks and runs `executable` with `argv` (argv[0] first); `new_group` puts the child in its own process
/// group (a terminal's Ctrl-C then reaches only the parent, which forwards it). The child is killed
/// (SIGKILL) when the thread that spawned it ends, the parent killed -9 included: children never outlive
/// their launcher. Returns the pid, -1 if fork failed; the child exits with 127 if exec fails.
pid_t spawn_process(const std::string& executable, const std::vector<std::string>& argv, bool new_group);

/// A waitpid status in words: "exited with status 1", "was killed by signal 9".
std::string exit_text(int wait_status);

/// One process to supervise.
struct SupervisedProcess {
  std::string name;        // the name it reports under (ComponentStatus.process_name)
  std::string label;       // in messages: "process 'plant' [plant (plant)]"
  std::string executable;  // e.g. /proc/self/exe
  std::vector<std::string> argv;          // first start (argv[0] first)
  std::vector<std::string> restart_argv;  // restarts; empty: argv
  RestartPolicy restart{RestartPolicy::kNever};
  // on-failure: at most max_restarts restarts within restart_window_s (older ones no longer count: the
  // budget recovers), else the deployment fails. The k-th restart in the window waits
  // min(restart_backoff_s 2^(k-1), restart_backoff_max_s) after the failure.
  int max_restarts{3};
  double restart_window_s{60.0};
  double restart_backoff_s{0.05};
  double restart_backoff_max_s{2.0};
  StartOrder start{StartOrder::kImmediately};
};

struct SupervisorOptions {
  double discovery_timeout_s{20.0};  // the late processes start at the latest this long after the first ones (s)
  double poll_period_s{0.02};        // how often children are checked when nothing happens (s)
};

/// How run() ended: exit_code 0 when every process ended cleanly or was stopped; 1 with `failure` naming
/// the process that failed to start or died without a restart left (the others were then stopped).
struct SupervisorResult {
  int exit_code{0};
  std::string failure;
};

/// Starts, watches, restarts and stops a set of processes.
///   start:   the immediate processes at once, the after-discovery ones once every running immediate
///            process has reported (reported()) or discovery_timeout_s has passed;
///   restart: a process that did not exit with status 0 is started again (restart_argv), after its backoff,
///            if its policy is on-failure, it has restarts left in its window and it did not exit with
///            status 2 (a configuration error: starting it again would fail the same way); otherwise the
///            deployment fails: SIGTERM to the others;
///   stop:    on `stop`, SIGTERM to every running process; run() returns once all have ended.
/// Every event is one line to the log function: "[info] process 'a' [...] exited with status 0",
/// "[warn] ...; restart 1 of 3 in 0.05 s", "[error] ...; stopping the deployment".
class Supervisor {
 public:
  using LogFunction = std::function<void(log::Level level, const std::string& text)>;

  /// `log` null: mavstack::log with origin "supervisor".
  Supervisor(std::vector<SupervisedProcess> processes, const SupervisorOptions& options, LogFunction log = nullptr);
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  /// Process `name` has reported (its first status); thread-safe, e.g. from a DDS reader's thread.
  void reported(const std::string& name);

  /// Supervises until every started process has ended (see the class comment). Call once.
  SupervisorResult run(const std::atomic<bool>& stop);

  /// Restarts of process i (in constructor order); read it once run() has returned (not synchronized).
  int restarts(std::size_t i) const { return children_[i].restarts; }

 private:
  struct Child {
    SupervisedProcess process;
    pid_t pid{-1};  // -1: not started (yet)
    int restarts{0};                      // in all
    std::vector<std::uint64_t> failed_ns;  // failures that led to a restart, within the window
    std::uint64_t restart_at_ns{0};       // a restart is pending (pid -1) until then; 0: none
    bool done{false};
  };
  void start(Child& child, const std::vector<std::string>& argv);
  void start_late_if_ready(std::uint64_t discovery_deadline_ns);
  // Reaps `child` if it ended; true if it did.
  bool reap(Child& child);
  // Whether a failed child is started again (policy, exit status, budget in the window at now_ns).
  bool may_restart(Child& child, int wait_status, std::uint64_t now_ns) const;
  void start_due_restarts(std::uint64_t now_ns);
  void stop_all(int signal);
  void write(log::Level level, const std::string& text) const;

  std::vector<Child> children_;
  SupervisorOptions options_;
  LogFunction log_;
  std::mutex reported_mutex_;
  std::set<std::string> reported_;
  bool late_started_{false};
  bool stopping_{false};
  SupervisorResult result_;
};
}  // namespace mavstack::runtime
