#pragma once
// Reading MCAP files written by McapWriter (chunks uncompressed, lz4 or zstd), for offline tools (`mav report`,
// `mav replay`, `mav sysid FILE.mcap`). Every length, count and nesting in the file is checked against the spec
// and the bytes that hold it before use: a damaged or hostile file costs at most its own size plus one chunk.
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

/// A chunk's records are decompressed only if its uncompressed_size is at most this (and at most what its
/// compressed bytes can expand to: 256x for lz4, 32768x for zstd).
constexpr std::uint64_t kMaxMcapChunkBytes = std::uint64_t{1} << 30;

/// What read_mcap read. `damage` empty: the whole file, up to its footer and closing magic.
struct McapReadResult {
  std::uint64_t messages{0};    // messages handed to on_message
  std::uint64_t good_bytes{0};  // the file up to the end of its last good top-level record (bytes)
  std::uint64_t file_bytes{0};  // size of the file (bytes)
  std::string damage;           // what ended the reading early, e.g. "chunk at byte 4242: CRC mismatch (...)"
};

/// Calls `on_message` for every message in file order, up to the first damage: a record or chunk that is cut
/// short, claims more bytes than it has, nests a chunk in a chunk, fails its CRC (if nonzero) or does not
/// decompress to its uncompressed_size; a missing footer (what kill -9 leaves) or garbage after it. A chunk is
/// read whole or not at all: the messages of a damaged chunk are not delivered. Damage is not an error: the
/// result says what was lost and the caller warns (see damage_warning).
/// @throws std::runtime_error if the file cannot be opened, is not MCAP (no leading magic), or has a chunk
/// compressed with something other than lz4 and zstd.
McapReadResult read_mcap(const std::string& path, const std::function<void(const McapMessage&)>& on_message);

/// "warning: FILE: DAMAGE (read N messages up to byte X of Y)", or "" if `result` has no damage.
std::string damage_warning(const std::string& path, const McapReadResult& result);
}  // namespace mavstack::recorder
