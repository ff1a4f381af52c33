#pragma once
// MCAP writer (https://mcap.dev/spec), pure C++: chunked, compressed (zstd by default, lz4 or none),
// indexed, no DDS.
//
// File layout: magic, Header, chunks (each followed by its MessageIndex records), DataEnd, summary
// (Schema, Channel, Statistics, ChunkIndex records), SummaryOffset records, Footer, magic.
// Every chunk repeats the Schema and Channel records of the channels it carries, before their first
// message in it, so each chunk decodes on its own. A chunk goes to the file (and is flushed) as soon as it
// closes, so a file cut by kill -9 stays readable by a stream reader up to its last complete chunk
// (a chunk is compressed whole before it is written: compression changes nothing there).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mavstack::recorder {
namespace detail {
class ChunkCompressor;
}

/// Compression of the chunks' records: MCAP's "" (none), "lz4" (LZ4 frame) and "zstd".
enum class McapCompression { kNone, kLz4, kZstd };
/// "none", "lz4" or "zstd". @throws std::invalid_argument naming the known ones.
McapCompression parse_mcap_compression(const std::string& name);
/// "none", "lz4" or "zstd" (the CLI's names; MCAP writes "" for none).
const char* compression_name(McapCompression compression);

/// CRC-32 (ISO-HDLC, as zlib and MCAP use), continued from `crc` (0 to start).
uint32_t crc32(const void* data, std::size_t size, uint32_t crc = 0);

struct McapWriterOptions {
  std::size_t chunk_size_bytes = 1u << 20;    // close a chunk once its records reach this size
  uint64_t chunk_duration_ns = 1'000'000'000;  // ... or once it spans this much log time
  std::string library = "mavstack-recorder";  // Header.library (Header.profile stays empty)
  bool fsync_chunks = false;                   // fsync after each chunk, not only fflush
  McapCompression compression = McapCompression::kZstd;  // of each chunk's records
  int compression_level = 0;                   // 0: the library's default (zstd 3, lz4 fast mode)
};

struct McapStatistics {
  uint64_t message_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;  // ns, 0 without messages
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

/// Not thread-safe: one thread writes (the recorder's receive thread).
class McapWriter {
 public:
  /// Creates (truncates) `path` and writes magic and Header. @throws std::system_error if it cannot.
  explicit McapWriter(const std::string& path, McapWriterOptions options = {});
  /// close(), errors swallowed.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Returns the schema id (1, 2, ...). `data` is the schema text (e.g. IDL).
  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Returns the channel id (0, 1, ...). @throws std::invalid_argument for an unknown schema id.
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata = {});
  /// Appends one message to the open chunk (sequence: per-channel counter from 1). Closes the chunk when
  /// it is full. @throws std::invalid_argument for an unknown channel, std::system_error on write errors.
  void write_message(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns, const void* data,
                     std::size_t size);
  /// Closes the open chunk if it has messages and it began more than chunk_duration_ns before `now_ns`
  /// (log-time clock): bounds what a kill -9 loses while messages trickle in slowly or stop.
  void flush_if_older(uint64_t now_ns);
  /// Writes the open chunk (if any) to the file now.
  void flush_chunk();
  /// Last chunk, DataEnd, summary, summary offsets, Footer, magic; then closes the file. Idempotent.
  void close();

  const McapStatistics& statistics() const { return stats_; }
  bool is_open() const { return file_ != nullptr; }
  /// Bytes written to the file so far (its size once closed).
  uint64_t bytes_written() const { return offset_; }
  /// Bytes of chunk records before compression, written so far (the file's size without compression).
  uint64_t uncompressed_chunk_bytes() const { return uncompressed_chunk_bytes_; }

 private:
  struct Schema {
    std::string name, encoding, data;
  };
  struct Channel {
    uint16_t schema_id;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
    uint32_t sequence = 0;
  };
  struct ChunkIndexEntry {
    uint64_t start_time, end_time, chunk_start, chunk_length;
    std::map<uint16_t, uint64_t> message_index_offsets;
    uint64_t message_index_length, compressed_size, uncompressed_size;
  };

  void write_raw(const std::string& bytes);  // to the file, CRC of the data section kept up to date
  std::string schema_record(uint16_t id) const;
  std::string channel_record(uint16_t id) const;

  std::FILE* file_ = nullptr;
  std::string path_;
  McapWriterOptions options_;
  uint64_t offset_ = 0;         // bytes written to the file
  uint32_t data_crc_ = 0;       // CRC of everything written before DataEnd
  std::vector<Schema> schemas_;  // id = index + 1
  std::vector<Channel> channels_;  // id = index
  McapStatistics stats_;
  std::vector<ChunkIndexEntry> chunk_indexes_;
  std::unique_ptr<detail::ChunkCompressor> compressor_;
  std::string compressed_;  // reused buffer
  uint64_t uncompressed_chunk_bytes_ = 0;

  // The open chunk.
  std::string chunk_;  // its records
  uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  uint64_t chunk_messages_ = 0;
  std::vector<bool> chunk_has_schema_, chunk_has_channel_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_message_index_;  // log time, offset
};
}  // namespace mavstack::recorder
