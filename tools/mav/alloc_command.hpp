#pragma once

#include <string>
#include <vector>

namespace mavstack::tools {

/// `mav alloc VEHICLE.yaml --accel WX WY WZ --thrust T [--failed i,j] [--json]`: one allocation
/// (Eq. 17) for the vehicle file, printed as a table or JSON. Rotors are numbered from 1;
/// --failed replaces the file's allocation.failed_rotors. Exit 0, or 2 on a config error
/// (file:line:col: key: reason) or bad arguments (with the usage).
int run_alloc(const std::vector<std::string>& args);

}  // namespace mavstack::tools
