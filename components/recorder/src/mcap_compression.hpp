#pragma once
// Chunk compression of MCAP files (spec: "lz4" is the LZ4 frame format, "zstd" a Zstandard frame), with
// Debian's liblz4 and libzstd. Private to mavstack_mcap: the writer compresses, the reader decompresses.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "mavstack/recorder/mcap_writer.hpp"

namespace mavstack::recorder::detail {

/// Compresses chunk records; keeps its (de)compression contexts between calls. Not thread-safe.
class ChunkCompressor {
 public:
  ChunkCompressor(McapCompression compression, int level);
  ~ChunkCompressor();
  ChunkCompressor(const ChunkCompressor&) = delete;
  ChunkCompressor& operator=(const ChunkCompressor&) = delete;

  /// `records` compressed into `*out` (replaced). @throws std::runtime_error naming the library's error.
  void compress(const std::string& records, std::string* out);

 private:
  McapCompression compression_;
  int level_;
  struct Contexts;
  std::unique_ptr<Contexts> contexts_;
};

/// Decompresses one chunk's records compressed with `compression` (MCAP's name: "lz4" or "zstd") into
/// `*out`, which must come out `uncompressed_size` bytes long.
/// @throws std::runtime_error for an unknown compression or data that does not decompress to that size.
void decompress_chunk(const std::string& compression, const std::uint8_t* data, std::size_t size,
                      std::uint64_t uncompressed_size, std::string* out);
}  // namespace mavstack::recorder::detail
