#pragma once
// Offline identification on a recording (MCAP of `mav record`, `mav fly --record` or `mav sysid
// --record-samples`): imu and rotor_speeds decoded from their CDR into OfflineIdentification.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "mavstack/sysid/identification.hpp"

namespace mavstack::sysid {
/// A time window [from_ns, to_ns) of a flight (e.g. one flight phase); default: everything.
struct TimeWindow {
  std::uint64_t from_ns{0};
  std::uint64_t to_ns{std::numeric_limits<std::uint64_t>::max()};
  bool contains(std::uint64_t stamp_ns) const { return stamp_ns >= from_ns && stamp_ns < to_ns; }
};

/// The window of the flight phase named `phase` (its last FlightPhase message); nullopt if there is none.
/// @throws std::runtime_error if the file cannot be read as MCAP.
std::optional<TimeWindow> find_flight_phase(const std::string& file, const std::string& phase);

struct RecordingIdentification {
  std::uint64_t messages{0};      // every message of the recording (up to its damage, if any)
  std::uint64_t undecodable{0};   // imu or rotor_speeds messages whose CDR did not decode
  std::uint64_t imu{0};           // imu samples inside the window
  std::uint64_t rotor_speeds{0};  // rotor_speeds samples inside the window (bad rotor count or unit included)
  OfflineIdentification identification;  // fed with the window's samples
  std::string damage_warning;            // recorder::damage_warning of the reading: "" if the file read whole
};

/// recording -> samples -> estimator: every imu and rotor_speeds message of `file` inside `window`, in
/// recording order, through OfflineIdentification for `setup`'s vehicle. Rotor speeds with a bad rotor
/// count or unit are counted but not paired. @throws std::runtime_error if the file cannot be read as MCAP.
RecordingIdentification identify_recording(const std::string& file, const allocation::AllocationSetup& setup,
                                           const TimeWindow& window = {}, const SysidOptions& options = {});
}  // namespace mavstack::sysid
