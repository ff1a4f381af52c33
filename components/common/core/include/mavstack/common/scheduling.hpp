#pragma once
// OS scheduling of a process and its threads (Linux): CPU affinity and SCHED_FIFO priority.
#include <string>
#include <vector>

namespace mavstack::scheduling {
/// "0,1": as `mav run --cpus` takes them.
std::string cpu_list(const std::vector<int>& cpus);
/// Pins the calling process to `cpus` (empty: any) and runs it at SCHED_FIFO `realtime_priority` (0: normal).
/// Call before creating the participant: threads inherit both. Warns under `name` and goes on without
/// what it may not set (no CAP_SYS_NICE, a CPU that does not exist).
void apply_scheduling(const std::string& name, const std::vector<int>& cpus, int realtime_priority);
/// Moves the calling thread one SCHED_FIFO priority below its own, if it runs at SCHED_FIFO above 1, so
/// that its work waits for a control chain that shares its CPU. Returns the new priority; 0 if unchanged
/// (normal scheduling, priority 1, or not permitted).
int lower_thread_realtime_priority();
}  // namespace mavstack::scheduling
