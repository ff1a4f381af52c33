#pragma once
// `mav replay`: publish a recording's samples again over Fast DDS with their recorded timing.
#include <atomic>
#include <string>
#include <vector>

namespace mavstack::tools {
/// `mav replay FILE.mcap [--topics a,b,...] [--rate X] [--domain N] [--wait-readers N]`: one writer per
/// replayed topic (catalog QoS; best-effort ones 64 deep), waits up to 10 s for N readers on each (default
/// 1), then writes every sample unchanged (stamps and seq as recorded) at its due time
/// (replay::make_schedule: X times real time; 0 as fast as possible, which best-effort readers cannot
/// follow without losses; after a stall the rest keeps its spacing, replay::ReplayPacer) until the end or
/// `stop`; prints per topic how many were sent.
/// Returns 0, 2 for bad arguments or an unreadable recording (before any DDS entity exists), 1 on a DDS error.
int run_replay(const std::vector<std::string>& args, const std::atomic<bool>& stop);
}  // namespace mavstack::tools
