#pragma once
// `mav traj`: plan a trajectory request offline (Sec. IV), for inspection and independent checks.
#include <string>
#include <vector>

namespace mavstack::tools {
/// `mav traj plan REQUEST.yaml [--json]`. With --json stdout holds exactly one JSON object
/// {"optimize", "degree", "segments": [{"duration", "coefficients": {"x", "y", "z", "yaw"}}], "cost"}
/// (coefficients lowest power first, local time, SI units, full precision); without it a readable
/// summary. A bad request prints file:line:col: key: reason on stderr and returns 2.
int run_traj(const std::vector<std::string>& args);
}  // namespace mavstack::tools
