// The supervisor on small child processes (/bin/sh, /bin/sleep): restart policy, start order, stop.
// Every wait is bounded; run() is watched from the test thread and stopped if it overruns.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <chrono>
#include <cstdlib>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "mavstack/runtime/supervisor.hpp"

namespace mavstack::runtime {
namespace {
constexpr auto kRunBound = std::chrono::seconds(20);  // every run below ends within well under this

struct Logged {
  log::Level level;
  std::string text;
};

// A supervisor with its log kept, run on its own thread.
class SupervisedRun {
 public:
  SupervisedRun(std::vector<SupervisedProcess> processes, const SupervisorOptions& options)
      : supervisor_(std::move(processes), options,
                    [this](log::Level level, const std::string& text) { log_.push_back({level, text}); }) {
    result_ = std::async(std::launch::async, [this] { return supervisor_.run(stop_); });
  }
  ~SupervisedRun() {
    if (result_.valid()) {
      stop_ = true;
      result_.wait();
    }
  }
  Supervisor& supervisor() { return supervisor_; }
  void stop() { stop_ = true; }
  /// The result, or a failure if run() has not returned within kRunBound (it is then stopped).
  SupervisorResult result() {
    if (result_.wait_for(kRunBound) != std::future_status::ready) {
      ADD_FAILURE() << "run() did not return within the bound";
      stop_ = true;
    }
    return result_.get();
  }
  /// The log once run() has returned.
  bool logged(log::Level level, const std::string& text) const {
    return std::any_of(log_.begin(), log_.end(), [&](const Logged& l) { return l.level == level && l.text == text; });
  }
  std::string log_text() const {
    std::string o;
    for (const Logged& l : log_) o += std::string(log::level_name(l.level)) + ": " + l.text + "\n";
    return o;
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<Logged> log_;  // written by run()'s thread only, read after it returned
  Supervisor supervisor_;
  std::future<SupervisorResult> result_;
};

SupervisedProcess shell(const std::string& name, const std::string& script) {
  SupervisedProcess p;
  p.name = name;
  p.label = "process '" + name + "'";
  p.executable = "/bin/sh";
  p.argv = {"sh", "-c", script};
  return p;
}

SupervisorOptions fast() {
  SupervisorOptions o;
  o.discovery_timeout_s = 60.0;
  o.poll_period_s = 0.005;
  return o;
}

// A scratch directory for marker files, removed with the test.
class SupervisorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char dir[] = "/tmp/supervisor_test_XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    dir_ = dir;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  std::string marker(const std::string& name) const { return dir_ + "/" + name; }
  // Waits (bounded) until `path` exists.
  static bool appears(const std::string& path) {
    const auto until = std::chrono::steady_clock::now() + kRunBound;
    while (access(path.c_str(), F_OK) != 0) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  std::string dir_;
};

// On-failure: a process that keeps failing is started again max_restarts times, then the deployment fails
// naming it, and its running sibling is stopped with SIGTERM.
TEST_F(SupervisorTest, OnFailureRestartsUpToTheMaximumThenStopsTheRest) {
  SupervisedProcess bad = shell("bad", "exit 1");
  bad.restart = RestartPolicy::kOnFailure;
  bad.max_restarts = 2;
  SupervisedRun run({shell("sleeper", "exec sleep 30"), bad}, fast());
  const SupervisorResult r = run.result();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.failure, "process 'bad' exited with status 1");
  EXPECT_EQ(run.supervisor().restarts(1), 2);
  EXPECT_EQ(run.supervisor().restarts(0), 0);
  EXPECT_TRUE(run.logged(log::Level::kWarn, "process 'bad' exited with status 1; restart 1 of 2 in 0.05 s")) << run.log_text();
  EXPECT_TRUE(run.logged(log::Level::kWarn, "process 'bad' exited with status 1; restart 2 of 2 in 0.1 s")) << run.log_text();
  EXPECT_TRUE(run.logged(log::Level::kError, "process 'bad' exited with status 1; stopping the deployment"))
      << run.log_text();
  EXPECT_TRUE(run.logged(log::Level::kInfo, "process 'sleeper' was killed by signal 15")) << run.log_text();
}

// Backoff: the k-th restart in the window starts min(backoff 2^(k-1), max) after the failure, so the starts
// of a process that fails at once are at least 0.1, 0.2, 0.3, 0.3 s apart (lower bounds: a busy machine
// only adds to them).
TEST_F(SupervisorTest, RestartsBackOffExponentiallyUpToTheMaximum) {
  SupervisedProcess bad = shell("bad", "date +%s%N >> '" + marker("starts") + "'; exit 1");
  bad.restart = RestartPolicy::kOnFailure;
  bad.max_restarts = 4;
  bad.restart_backoff_s = 0.1;
  bad.restart_backoff_max_s = 0.3;
  SupervisedRun run({bad}, fast());
  const SupervisorResult r = run.result();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(run.supervisor().restarts(0), 4);
  std::vector<long long> starts;
  FILE* f = std::fopen(marker("starts").c_str(), "r");
  ASSERT_NE(f, nullptr);
  long long ns = 0;
  while (std::fscanf(f, "%lld", &ns) == 1) starts.push_back(ns);
  std::fclose(f);
  ASSERT_EQ(starts.size(), 5u);
  const double expected[4] = {0.1, 0.2, 0.3, 0.3};
  for (std::size_t k = 1; k < starts.size(); ++k) {
    EXPECT_GE(static_cast<double>(starts[k] - starts[k - 1]) * 1e-9, expected[k - 1]) << "restart " << k;
  }
  EXPECT_TRUE(run.logged(log::Level::kWarn, "process 'bad' exited with status 1; restart 3 of 4 in 0.3 s"))
      << run.log_text();
}

// The budget recovers: restarts older than restart_window_s no longer count. A process that fails every
// 0.4 s or later outlives a budget of 1 restart per 0.3 s (it ends cleanly on its fourth start), and the
// same process with the budget per minute fails the deployment on its second failure.
TEST_F(SupervisorTest, RestartBudgetRecoversAfterTheWindow) {
  const std::string script = "echo x >> '" + marker("runs") + "'; [ $(wc -l < '" + marker("runs") +
                             "') -ge 4 ] && exit 0; sleep 0.4; exit 1";
  SupervisedProcess p = shell("flaky", script);
  p.restart = RestartPolicy::kOnFailure;
  p.max_restarts = 1;
  p.restart_window_s = 0.3;
  {
    SupervisedRun run({p}, fast());
    const SupervisorResult r = run.result();
    EXPECT_EQ(r.exit_code, 0) << r.failure << "\n" << run.log_text();
    EXPECT_EQ(run.supervisor().restarts(0), 3);
  }
  std::remove(marker("runs").c_str());
  p.restart_window_s = 60.0;
  SupervisedRun run({p}, fast());
  const SupervisorResult r = run.result();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(run.supervisor().restarts(0), 1);
}

// Exit status 2 is a configuration error: starting the process again would fail the same way.
TEST_F(SupervisorTest, AConfigurationErrorIsNotRestarted) {
  SupervisedProcess p = shell("misconfigured", "exit 2");
  p.restart = RestartPolicy::kOnFailure;
  SupervisedRun run({p}, fast());
  const SupervisorResult r = run.result();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.failure, "process 'misconfigured' exited with status 2");
  EXPECT_EQ(run.supervisor().restarts(0), 0);
}

// A stop during a pending restart calls it off: the run ends at once, nothing is started again.
TEST_F(SupervisorTest, StopCallsOffAPendingRestart) {
  SupervisedProcess p = shell("slow_back", "echo x >> '" + marker("runs") + "'; exit 1");
  p.restart = RestartPolicy::kOnFailure;
  p.restart_backoff_s = 30.0;
  p.restart_backoff_max_s = 30.0;
  SupervisedRun run({p}, fast());
  ASSERT_TRUE(appears(marker("runs")));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  run.stop();
  EXPECT_EQ(run.result().exit_code, 0);
  std::FILE* f = std::fopen(marker("runs").c_str(), "r");
  ASSERT_NE(f, nullptr);
  int lines = 0;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) lines += c == '\n';
  std::fclose(f);
  EXPECT_EQ(lines, 1);
}

// Never: the first failure fails the deployment, without a restart.
TEST_F(SupervisorTest, NeverPolicyFailsOnTheFirstFailure) {
  SupervisedRun run({shell("once", "exit 3")}, fast());
  const SupervisorResult r = run.result();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.failure, "process 'once' exited with status 3");
  EXPECT_EQ(run.supervisor().restarts(0), 0);
}

// A restart runs restart_argv (mav launch restarts without the observer wait); a clean exit then ends it.
TEST_F(SupervisorTest, RestartRunsTheRestartArguments) {
  SupervisedProcess p = shell("flaky", "exit 1");
  p.restart = RestartPolicy::kOnFailure;
  p.restart_argv = {"sh", "-c", "exit 0"};
  SupervisedRun run({p}, fast());
  const SupervisorResult r = run.result();
  EXPECT_EQ(r.exit_code, 0) << r.failure;
  EXPECT_EQ(run.supervisor().restarts(0), 1);
  EXPECT_TRUE(run.logged(log::Level::kInfo, "process 'flaky' exited with status 0")) << run.log_text();
}

// Every process exiting 0 ends the run with 0 (the late ones too: nothing else to wait for).
TEST_F(SupervisorTest, CleanExitsEndTheRun) {
  SupervisedProcess late = shell("late", "exit 0");
  late.start = StartOrder::kAfterDiscovery;
  SupervisorOptions o = fast();
  o.discovery_timeout_s = 0.0;
  SupervisedRun run({shell("a", "exit 0"), late}, o);
  const SupervisorResult r = run.result();
  EXPECT_EQ(r.exit_code, 0) << r.failure;
  EXPECT_TRUE(run.logged(log::Level::kInfo, "process 'a' exited with status 0")) << run.log_text();
  EXPECT_TRUE(run.logged(log::Level::kInfo, "process 'late' exited with status 0")) << run.log_text();
}

// Stop: SIGTERM to every running child; the run ends with 0 once all have ended, none is restarted.
TEST_F(SupervisorTest, StopTerminatesEveryChild) {
  SupervisedProcess b = shell("b", "touch '" + marker("b") + "'; exec sleep 30");
  b.restart = RestartPolicy::kOnFailure;
  SupervisedRun run({shell("a", "touch '" + marker("a") + "'; exec sleep 30"), b}, fast());
  ASSERT_TRUE(appears(marker("a")) && appears(marker("b")));
  run.stop();
  const SupervisorResult r = run.result();
  EXPECT_EQ(r.exit_code, 0) << r.failure;
  EXPECT_EQ(run.supervisor().restarts(1), 0);
  EXPECT_TRUE(run.logged(log::Level::kInfo, "stopping")) << run.log_text();
  EXPECT_TRUE(run.logged(log::Level::kInfo, "process 'a' was killed by signal 15")) << run.log_text();
  EXPECT_TRUE(run.logged(log::Level::kInfo, "process 'b' was killed by signal 15")) << run.log_text();
}

// After discovery: the late process starts only once the immediate one has reported. The late process
// checks the order itself: the test writes the "reported" marker before it reports.
TEST_F(SupervisorTest, LateProcessWaitsForTheReport) {
  SupervisedProcess late = shell("late", "test -e '" + marker("reported") + "' || touch '" + marker("too_early") +
                                             "'; touch '" + marker("late") + "'; exec sleep 30");
  late.start = StartOrder::kAfterDiscovery;
  SupervisedRun run({shell("first", "touch '" + marker("first") + "'; exec sleep 30"), late}, fast());
  ASSERT_TRUE(appears(marker("first")));
  std::system(("touch '" + marker("reported") + "'").c_str());
  run.supervisor().reported("first");
  EXPECT_TRUE(appears(marker("late")));
  EXPECT_NE(access(marker("too_early").c_str(), F_OK), 0) << "started before the first process reported";
  run.stop();
  EXPECT_EQ(run.result().exit_code, 0);
  EXPECT_FALSE(run.logged(log::Level::kWarn, "not every process reported within 60 s; starting the rest"));
}

// Without reports the late processes start after discovery_timeout_s, with a warning.
TEST_F(SupervisorTest, DiscoveryTimeoutStartsTheRest) {
  SupervisedProcess late = shell("late", "touch '" + marker("late") + "'");
  late.start = StartOrder::kAfterDiscovery;
  SupervisorOptions o = fast();
  o.discovery_timeout_s = 0.2;
  SupervisedRun run({shell("first", "exec sleep 30"), late}, o);
  EXPECT_TRUE(appears(marker("late")));
  run.stop();
  EXPECT_EQ(run.result().exit_code, 0);
  EXPECT_TRUE(run.logged(log::Level::kWarn, "not every process reported within 0 s; starting the rest"))
      << run.log_text();
}

// Children never outlive their launcher: a launcher killed -9 takes its children with it (the kernel's
// parent-death signal, spawn_process). The launcher is a forked copy of this test running a supervisor;
// its child writes its pid, the test kills the launcher and waits (bounded) for the child to be gone.
TEST_F(SupervisorTest, ChildrenDieWithALauncherKilledByNine) {
  const pid_t launcher = fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    std::atomic<bool> stop{false};
    Supervisor s({shell("child", "echo $$ > '" + marker("pid.tmp") + "'; mv '" + marker("pid.tmp") + "' '" +
                                     marker("pid") + "'; exec sleep 30")},
                 fast(), [](log::Level, const std::string&) {});
    s.run(stop);
    _exit(0);
  }
  ASSERT_TRUE(appears(marker("pid")));
  int child = 0;
  FILE* f = std::fopen(marker("pid").c_str(), "r");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(std::fscanf(f, "%d", &child), 1);
  std::fclose(f);
  ASSERT_EQ(kill(child, 0), 0) << "the child is not running";
  kill(launcher, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(launcher, &status, 0), launcher);
  // Gone, or a zombie nobody has reaped yet (it was reparented): either way no longer running.
  auto running = [child] {
    FILE* stat = std::fopen(("/proc/" + std::to_string(child) + "/stat").c_str(), "r");
    if (stat == nullptr) return false;
    int pid = 0;
    char name[64] = {0};
    char state = '?';
    const int n = std::fscanf(stat, "%d %63s %c", &pid, name, &state);
    std::fclose(stat);
    return n == 3 && state != 'Z' && state != 'X';
  };
  const auto until = std::chrono::steady_clock::now() + kRunBound;
  while (running() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_FALSE(running()) << "child " << child << " outlived its launcher";
  if (running()) kill(child, SIGKILL);
}

// spawn_process runs the program; exit_text words a status.
TEST(SpawnProcess, RunsTheProgramAndWordsItsStatus) {
  const pid_t pid = spawn_process("/bin/sh", {"sh", "-c", "exit 7"}, true);
  ASSERT_GT(pid, 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_EQ(exit_text(status), "exited with status 7");
  const pid_t missing = spawn_process("/no/such/program", {"x"}, false);
  ASSERT_EQ(waitpid(missing, &status, 0), missing);
  EXPECT_EQ(exit_text(status), "exited with status 127");
}
}  // namespace
}  // namespace mavstack::runtime
