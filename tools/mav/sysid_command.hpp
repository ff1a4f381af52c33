#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace mavstack::tools {
/// Offline identification of k on a recording (`mav sysid FILE.mcap ...`).
struct RecordingOptions {
  std::string vehicle_file;  // geometry (A of Eq. 15) and rotor speed unit
  std::string output;        // identified lumped vehicle file ("" none)
  std::string phase;         // only the samples of this flight phase ("" all)
  std::string truth_file;    // physical-form vehicle to compare with ("" none)
  std::string csv;           // the estimates' history (deploy/sysid/convergence.gp input, "" none)
};
/// Prints the estimates (and the comparison) to `out_text`. Returns 0, or 1/2 (message on stderr).
int identify_recording(const std::string& file, const RecordingOptions& options, std::FILE* out_text);

/// `mav sysid --simulate VEHICLE.yaml [--scenario S.yaml] [--seconds S] [--seed N] [--csv FILE]
/// [--output FILE]`: flies the excitation scenario (default deploy/scenarios/excitation.yaml, its
/// vehicle replaced by VEHICLE) in the plant core in-process, runs the Sec. III-D estimators on the
/// measured IMU and rotor speeds, prints each k with std, convergence time and error against the
/// vehicle's physical values, optionally writes the trace (CSV) and the lumped vehicle file.
/// Exit 0, 2 on bad arguments or a config error.
int run_sysid(const std::vector<std::string>& args);

}  // namespace mavstack::tools
