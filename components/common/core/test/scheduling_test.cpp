// OS scheduling of threads: lower_thread_realtime_priority, as a DDS reader's listener thread uses it
// (dds::EndpointOptions::listener_below_process_priority).
#include "mavstack/common/scheduling.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <thread>
#include <vector>

namespace mavstack::scheduling {
namespace {
// A thread at SCHED_FIFO moves one real-time priority down (its work then waits for the control chain);
// a thread at normal scheduling or at priority 1 is left as it is.
TEST(Scheduling, LowerThreadRealtimePriorityMovesAFifoThreadOneDown) {
  struct Seen {
    bool fifo_allowed{false};
    int first{-1}, priority_after_first{-1}, at_one{-1}, priority_at_one{-1}, normal{-1}, normal_policy{-1};
  } seen;
  std::thread([&] {
    seen.normal = lower_thread_realtime_priority();
    sched_param p{};
    pthread_getschedparam(pthread_self(), &seen.normal_policy, &p);
    p.sched_priority = 10;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) != 0) return;  // no CAP_SYS_NICE
    seen.fifo_allowed = true;
    seen.first = lower_thread_realtime_priority();
    int policy = 0;
    pthread_getschedparam(pthread_self(), &policy, &p);
    seen.priority_after_first = policy == SCHED_FIFO ? p.sched_priority : -1;
    p.sched_priority = 1;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    seen.at_one = lower_thread_realtime_priority();
    pthread_getschedparam(pthread_self(), &policy, &p);
    seen.priority_at_one = policy == SCHED_FIFO ? p.sched_priority : -1;
  }).join();
  EXPECT_EQ(seen.normal, 0);
  EXPECT_EQ(seen.normal_policy, SCHED_OTHER);
  if (!seen.fifo_allowed) GTEST_SKIP() << "SCHED_FIFO not permitted here";
  EXPECT_EQ(seen.first, 9);
  EXPECT_EQ(seen.priority_after_first, 9);
  EXPECT_EQ(seen.at_one, 0);
  EXPECT_EQ(seen.priority_at_one, 1);
}

// CPU lists read as `mav run --cpus` takes them.
TEST(Scheduling, CpuListIsCommaSeparated) {
  EXPECT_EQ(cpu_list({}), "");
  EXPECT_EQ(cpu_list({3}), "3");
  EXPECT_EQ(cpu_list({0, 1, 7}), "0,1,7");
}
}  // namespace
}  // namespace mavstack::scheduling
