#pragma once
// Reading MCAP files written by McapWriter (chunks uncompressed, lz4 or zstd), for offline tools (`mav report`,
// `mav replay`, `mav sysid FILE.mcap`).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mavstack::recorder {
struct McapMessage {
  std::string topic;        // channel topic, e.g. "mavstack/imu"
  std::string schema_name;  // e.g. "mavstack::msg::ImuSample"
  std::uint64_t log_time_ns{0};
  std::uint64_t publish_time_ns{0};
  std::vector<std::uint8_t> data;  // CDR with its 4-byte encapsulation header
};

/// Calls `on_message` for every message in file order. A file cut short (e.g. by kill -9) yields the
/// messages of its complete records; returns how many were read.
/// @throws std::runtime_error if the file cannot be opened, is not MCAP, uses a compression other than lz4 and
/// zstd, or has a complete chunk that does not decompress.
std::uint64_t read_mcap(const std::string& path, const std::function<void(const McapMessage&)>& on_message);
}  // namespace mavstack::recorder
