#pragma once

#include <string>
#include <vector>

namespace mavstack::tools {

/// `mav sysid --simulate VEHICLE.yaml [--scenario S.yaml] [--seconds S] [--seed N] [--csv FILE]
/// [--output FILE]`: flies the excitation scenario (default deploy/scenarios/excitation.yaml, its
/// vehicle replaced by VEHICLE) in the plant core in-process, runs the Sec. III-D estimators on the
/// measured IMU and rotor speeds, prints each k with std, convergence time and error against the
/// vehicle's physical values, optionally writes the trace (CSV) and the lumped vehicle file.
/// Exit 0, 2 on bad arguments or a config error.
int run_sysid(const std::vector<std::string>& args);

}  // namespace mavstack::tools
