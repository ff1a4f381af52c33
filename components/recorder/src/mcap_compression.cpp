#include "mcap_compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <stdexcept>

namespace mavstack::recorder {

McapCompression parse_mcap_compression(const std::string& name) {
  if (name == "none") return McapCompression::kNone;
  if (name == "lz4") return McapCompression::kLz4;
  if (name == "zstd") return McapCompression::kZstd;
  throw std::invalid_argument("unknown compression '" + name + "' (known: none, lz4, zstd)");
}

const char* compression_name(McapCompression compression) {
  switch (compression) {
    case McapCompression::kLz4: return "lz4";
    case McapCompression::kZstd: return "zstd";
    case McapCompression::kNone: break;
  }
  return "none";
}

namespace detail {
struct ChunkCompressor::Contexts {
  ZSTD_CCtx* zstd = nullptr;
  LZ4F_preferences_t lz4{};
  ~Contexts() { ZSTD_freeCCtx(zstd); }
};

ChunkCompressor::ChunkCompressor(McapCompression compression, int level)
    : compression_(compression), level_(level), contexts_(std::make_unique<Contexts>()) {
  if (compression_ == McapCompression::kZstd) {
    contexts_->zstd = ZSTD_createCCtx();
    if (!contexts_->zstd) throw std::runtime_error("zstd: cannot create a compression context");
  }
  contexts_->lz4.compressionLevel = level_;  // 0: LZ4's default (fast mode)
}

ChunkCompressor::~ChunkCompressor() = default;

void ChunkCompressor::compress(const std::string& records, std::string* out) {
  if (compression_ == McapCompression::kZstd) {
    out->resize(ZSTD_compressBound(records.size()));
    const std::size_t n = ZSTD_compressCCtx(contexts_->zstd, out->data(), out->size(), records.data(), records.size(),
                                            level_ == 0 ? ZSTD_CLEVEL_DEFAULT : level_);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    out->resize(n);
  } else if (compression_ == McapCompression::kLz4) {
    // The content size in the frame header lets a reader size its buffer (MCAP gives it too).
    LZ4F_preferences_t prefs = contexts_->lz4;
    prefs.frameInfo.contentSize = records.size();
    out->resize(LZ4F_compressFrameBound(records.size(), &prefs));
    const std::size_t n = LZ4F_compressFrame(out->data(), out->size(), records.data(), records.size(), &prefs);
    if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
    out->resize(n);
  } else {
    *out = records;
  }
}

void decompress_chunk(const std::string& compression, const std::uint8_t* data, std::size_t size,
                      std::uint64_t uncompressed_size, std::string* out) {
  out->resize(uncompressed_size);
  if (compression == "zstd") {
    const std::size_t n = ZSTD_decompress(out->data(), out->size(), data, size);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd chunk: ") + ZSTD_getErrorName(n));
    if (n != uncompressed_size) throw std::runtime_error("zstd chunk: shorter than its uncompressed_size");
  } else if (compression == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
      throw std::runtime_error("lz4: cannot create a decompression context");
    }
    std::size_t in_pos = 0, out_pos = 0, hint = 1;
    while (hint != 0 && in_pos < size && out_pos <= out->size()) {
      std::size_t in_n = size - in_pos, out_n = out->size() - out_pos;
      hint = LZ4F_decompress(ctx, out->data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
      if (LZ4F_isError(hint)) {
        LZ4F_freeDecompressionContext(ctx);
        throw std::runtime_error(std::string("lz4 chunk: ") + LZ4F_getErrorName(hint));
      }
      if (in_n == 0 && out_n == 0) break;  // no progress: the output is full or the frame is cut
      in_pos += in_n;
      out_pos += out_n;
    }
    LZ4F_freeDecompressionContext(ctx);
    if (hint != 0 || out_pos != uncompressed_size) throw std::runtime_error("lz4 chunk: does not decompress to its uncompressed_size");
  } else {
    throw std::runtime_error("unsupported MCAP chunk compression '" + compression + "' (known: lz4, zstd)");
  }
}
}  // namespace detail
}  // namespace mavstack::recorder
