#pragma once
// `mav record`: record the stack's topics into an MCAP file with the Cyclone DDS recorder.
#include <atomic>
#include <string>
#include <vector>

namespace mavstack::tools {
/// `mav record FILE.mcap [--domain N] [--topics a,b,...] [--duration S] [--count N]`: records until `stop`
/// (SIGINT/SIGTERM) or a bound, closes the file with its summary, prints per topic how many messages were
/// recorded. Returns 0, 2 for bad arguments, 1 when recording failed.
int run_record(const std::vector<std::string>& args, const std::atomic<bool>& stop);
}  // namespace mavstack::tools
