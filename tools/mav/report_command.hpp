#pragma once
// `mav report`: the flight report of a recording (`mav fly --record`), from the recording alone.
#include <string>
#include <vector>

namespace mavstack::tools {
/// `mav report FILE.mcap [--json] [--out DIR]`: writes DIR/report.json, the plots (gnuplot from PATH) and
/// DIR/index.html (DIR defaults to FILE without .mcap plus "_report"); prints a summary, or with --json the
/// object of report.json. Exit 0; 2 for bad arguments or a file that is missing or not MCAP; 3 if a plot
/// could not be drawn (gnuplot missing or failing: JSON and HTML are written all the same); 1 if the
/// output cannot be written.
int run_report(const std::vector<std::string>& args);
}  // namespace mavstack::tools
