#pragma once
// What `mav fly` prints about a flight: the per-phase table and the --json object.
#include <string>
#include <vector>

#include "mavstack/scenario/flight_metrics.hpp"

namespace mavstack::tools {
/// {"scenario": NAME, "completed": BOOL, "phases": [{"name", "rms_m", "max_m", "rms_axis_m", "max_axis_m",
/// "duration_s", "samples"}, ...]} on one line with its newline; errors in m (%.9g), duration_s in s (%.6g).
std::string fly_json(const std::string& scenario, bool completed, const std::vector<scenario::PhaseMetrics>& phases);

/// The table on stdout: phase, rms, max, rms per axis (m), duration (s).
std::string fly_table(const std::vector<scenario::PhaseMetrics>& phases);

/// One log line per phase (stderr, without --json): "[info] [fly] NAME rms ... max ... (x, y, z) T s".
std::string fly_log_lines(const std::vector<scenario::PhaseMetrics>& phases);
}  // namespace mavstack::tools
