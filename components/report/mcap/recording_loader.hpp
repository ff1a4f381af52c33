#pragma once
// MCAP recording (as `mav fly --record` / `mav record` write it) -> report::Recording: decodes the CDR of
// the topics the report reads and keeps every message's stamps and sequence number.
#include <string>

#include "mavstack/report/recording.hpp"

namespace mavstack::report {
/// Reads `path`; a damaged or truncated file yields the messages up to its last good record, and what was
/// lost in Recording::damage_warning.
/// @throws std::runtime_error naming the file if it cannot be opened or is not MCAP.
Recording load_recording(const std::string& path);
}  // namespace mavstack::report
