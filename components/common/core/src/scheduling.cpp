#include "mavstack/common/scheduling.hpp"

#include <pthread.h>
#include <sched.h>

#include <cerrno>
#include <cstring>

#include "mavstack/common/log.hpp"

namespace mavstack::scheduling {
std::string cpu_list(const std::vector<int>& cpus) {
  std::string list;
  for (int c : cpus) list += (list.empty() ? "" : ",") + std::to_string(c);
  return list;
}

void apply_scheduling(const std::string& name, const std::vector<int>& cpus, int realtime_priority) {
  // Before the participant: threads inherit policy and affinity, so DDS's receive threads get them too.
  if (!cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int c : cpus) CPU_SET(c, &set);
    if (sched_setaffinity(0, sizeof set, &set) != 0) {
      log::warn(name, "cannot run on CPUs " + cpu_list(cpus) + ": " + std::strerror(errno) +
                               "; running on any CPU");
    } else {
      log::info(name, "on CPUs " + cpu_list(cpus));
    }
  }
  if (realtime_priority > 0) {
    // A process at SCHED_FIFO is not preempted by normal ones (recorder, ground station, builds); the
    // kernel's RT throttling (sched_rt_runtime_us) still leaves them 5 % of each second.
    sched_param param{};
    param.sched_priority = realtime_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      log::warn(name, "cannot run at SCHED_FIFO priority " + std::to_string(realtime_priority) + ": " +
                               std::strerror(errno) + "; running with normal scheduling");
    } else {
      log::info(name, "SCHED_FIFO priority " + std::to_string(realtime_priority));
    }
  }
}

int lower_thread_realtime_priority() {
  int policy = 0;
  sched_param param{};
  if (pthread_getschedparam(pthread_self(), &policy, &param) != 0) return 0;
  if (policy != SCHED_FIFO || param.sched_priority <= 1) return 0;
  --param.sched_priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0 ? param.sched_priority : 0;
}
}  // namespace mavstack::scheduling
