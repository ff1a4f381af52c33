#include "mavstack/recorder/mcap_writer.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <stdexcept>
#include <system_error>
#include <tuple>

#include "mcap_compression.hpp"

namespace mavstack::recorder {
namespace {
constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;

enum Op : uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
  kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};

// Little-endian primitives of the spec, appended to a byte string.
template <class T>
void put(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((static_cast<uint64_t>(v) >> (8 * i)) & 0xFF));
}
void put_string(std::string& out, const std::string& s) {  // also Bytes with a uint32 length
  put<uint32_t>(out, static_cast<uint32_t>(s.size()));
  out += s;
}
std::string record(Op op, const std::string& body) {
  std::string r;
  r.reserve(9 + body.size());
  put<uint8_t>(r, op);
  put<uint64_t>(r, body.size());
  r += body;
  return r;
}

const std::array<uint32_t, 256>& crc_table() {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}
}  // namespace

uint32_t crc32(const void* data, std::size_t size, uint32_t crc) {
  const auto& t = crc_table();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = t[(crc ^ p[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

McapWriter::McapWriter(const std::string& path, McapWriterOptions options)
    : path_(path),
      options_(std::move(options)),
      compressor_(std::make_unique<detail::ChunkCompressor>(options_.compression, options_.compression_level)) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::system_error(errno, std::generic_category(), "cannot create '" + path + "'");
  std::string head(kMagic, kMagicSize);
  std::string header;
  put_string(header, "");  // profile: empty, not ros1/ros2
  put_string(header, options_.library);
  head += record(kHeader, header);
  write_raw(head);
  if (std::fflush(file_) != 0) throw std::system_error(errno, std::generic_category(), "write '" + path_ + "'");
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {  // a destructor must not throw; close() explicitly to see the error
  }
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  if (schemas_.size() >= 0xFFFE) throw std::length_error("too many MCAP schemas");
  schemas_.push_back({name, encoding, data});
  chunk_has_schema_.push_back(false);
  return static_cast<uint16_t>(schemas_.size());
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  if (schema_id == 0 || schema_id > schemas_.size()) {
    throw std::invalid_argument("add_channel '" + topic + "': unknown schema id " + std::to_string(schema_id));
  }
  if (channels_.size() >= 0xFFFF) throw std::length_error("too many MCAP channels");
  channels_.push_back({schema_id, topic, message_encoding, metadata});
  chunk_has_channel_.push_back(false);
  return static_cast<uint16_t>(channels_.size() - 1);
}

std::string McapWriter::schema_record(uint16_t id) const {
  const Schema& s = schemas_[id - 1u];
  std::string b;
  put<uint16_t>(b, id);
  put_string(b, s.name);
  put_string(b, s.encoding);
  put_string(b, s.data);
  return record(kSchema, b);
}

std::string McapWriter::channel_record(uint16_t id) const {
  const Channel& c = channels_[id];
  std::string b;
  put<uint16_t>(b, id);
  put<uint16_t>(b, c.schema_id);
  put_string(b, c.topic);
  put_string(b, c.message_encoding);
  std::string map;
  for (const auto& [k, v] : c.metadata) {
    put_string(map, k);
    put_string(map, v);
  }
  put_string(b, map);  // Map<string, string>: uint32 byte length, then the pairs
  return record(kChannel, b);
}

void McapWriter::write_message(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns, const void* data,
                               std::size_t size) {
  if (!file_) throw std::logic_error("McapWriter: write after close");
  if (channel_id >= channels_.size()) {
    throw std::invalid_argument("write_message: unknown channel id " + std::to_string(channel_id));
  }
  Channel& ch = channels_[channel_id];
  // Schema and channel before the channel's first message in this chunk: every chunk stands alone.
  if (!chunk_has_schema_[ch.schema_id - 1u]) {
    chunk_ += schema_record(ch.schema_id);
    chunk_has_schema_[ch.schema_id - 1u] = true;
  }
  if (!chunk_has_channel_[channel_id]) {
    chunk_ += channel_record(channel_id);
    chunk_has_channel_[channel_id] = true;
  }
  chunk_message_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  put<uint8_t>(chunk_, kMessage);
  put<uint64_t>(chunk_, 2 + 4 + 8 + 8 + size);
  put<uint16_t>(chunk_, channel_id);
  put<uint32_t>(chunk_, ++ch.sequence);
  put<uint64_t>(chunk_, log_time_ns);
  put<uint64_t>(chunk_, publish_time_ns);
  chunk_.append(static_cast<const char*>(data), size);

  if (chunk_messages_ == 0 || log_time_ns < chunk_start_time_) chunk_start_time_ = log_time_ns;
  if (chunk_messages_ == 0 || log_time_ns > chunk_end_time_) chunk_end_time_ = log_time_ns;
  ++chunk_messages_;
  if (stats_.message_count == 0 || log_time_ns < stats_.message_start_time) stats_.message_start_time = log_time_ns;
  if (stats_.message_count == 0 || log_time_ns > stats_.message_end_time) stats_.message_end_time = log_time_ns;
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];

  if (chunk_.size() >= options_.chunk_size_bytes || chunk_end_time_ - chunk_start_time_ >= options_.chunk_duration_ns) {
    flush_chunk();
  }
}

void McapWriter::flush_if_older(uint64_t now_ns) {
  if (chunk_messages_ > 0 && now_ns > chunk_start_time_ && now_ns - chunk_start_time_ >= options_.chunk_duration_ns) {
    flush_chunk();
  }
}

void McapWriter::flush_chunk() {
  if (!file_ || chunk_messages_ == 0) return;
  const bool compressed = options_.compression != McapCompression::kNone;
  if (compressed) compressor_->compress(chunk_, &compressed_);
  const std::string& records = compressed ? compressed_ : chunk_;
  std::string b;
  put<uint64_t>(b, chunk_start_time_);
  put<uint64_t>(b, chunk_end_time_);
  put<uint64_t>(b, chunk_.size());  // uncompressed_size
  put<uint32_t>(b, crc32(chunk_.data(), chunk_.size()));  // of the uncompressed records
  put_string(b, compressed ? compression_name(options_.compression) : "");
  put<uint64_t>(b, records.size());  // records: uint64 length prefix
  b += records;
  std::string out = record(kChunk, b);

  ChunkIndexEntry index{chunk_start_time_, chunk_end_time_, offset_, out.size(), {}, 0, records.size(), chunk_.size()};
  const uint64_t index_start = offset_ + out.size();
  for (const auto& [channel, entries] : chunk_message_index_) {
    index.message_index_offsets[channel] = offset_ + out.size();
    std::string m;
    put<uint16_t>(m, channel);
    put<uint32_t>(m, static_cast<uint32_t>(entries.size() * 16));  // Array<Tuple<u64, u64>>: byte length
    for (const auto& [t, off] : entries) {
      put<uint64_t>(m, t);
      put<uint64_t>(m, off);
    }
    out += record(kMessageIndex, m);
  }
  index.message_index_length = offset_ + out.size() - index_start;
  write_raw(out);
  // One chunk is the unit that survives a crash: push it to the kernel now (and to the disk if asked).
  if (std::fflush(file_) != 0) throw std::system_error(errno, std::generic_category(), "write '" + path_ + "'");
  if (options_.fsync_chunks) ::fsync(fileno(file_));

  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  uncompressed_chunk_bytes_ += chunk_.size();
  chunk_.clear();
  chunk_messages_ = 0;
  chunk_message_index_.clear();
  chunk_has_schema_.assign(schemas_.size(), false);
  chunk_has_channel_.assign(channels_.size(), false);
}

void McapWriter::write_raw(const std::string& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::system_error(errno, std::generic_category(), "write '" + path_ + "'");
  }
  data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
  offset_ += bytes.size();
}

void McapWriter::close() {
  if (!file_) return;
  std::FILE* f = file_;
  try {
    flush_chunk();
    std::string data_end;
    put<uint32_t>(data_end, data_crc_);  // CRC of the data section from the leading magic on
    write_raw(record(kDataEnd, data_end));

    // Summary: one group per record type, each located by a SummaryOffset record.
    const uint64_t summary_start = offset_;
    std::string summary;
    std::vector<std::tuple<Op, uint64_t, uint64_t>> groups;  // opcode, start, length
    auto group = [&](Op op, const std::string& records) {
      if (records.empty()) return;
      groups.emplace_back(op, summary_start + summary.size(), records.size());
      summary += records;
    };
    std::string s;
    for (std::size_t i = 0; i < schemas_.size(); ++i) s += schema_record(static_cast<uint16_t>(i + 1));
    group(kSchema, s);
    s.clear();
    for (std::size_t i = 0; i < channels_.size(); ++i) s += channel_record(static_cast<uint16_t>(i));
    group(kChannel, s);
    {
      std::string b;
      put<uint64_t>(b, stats_.message_count);
      put<uint16_t>(b, static_cast<uint16_t>(schemas_.size()));
      put<uint32_t>(b, static_cast<uint32_t>(channels_.size()));
      put<uint32_t>(b, 0);  // attachment_count
      put<uint32_t>(b, 0);  // metadata_count
      put<uint32_t>(b, stats_.chunk_count);
      put<uint64_t>(b, stats_.message_start_time);
      put<uint64_t>(b, stats_.message_end_time);
      std::string map;
      for (const auto& [channel, count] : stats_.channel_message_counts) {
        put<uint16_t>(map, channel);
        put<uint64_t>(map, count);
      }
      put_string(b, map);
      group(kStatistics, record(kStatistics, b));
    }
    s.clear();
    for (const ChunkIndexEntry& c : chunk_indexes_) {
      std::string b;
      put<uint64_t>(b, c.start_time);
      put<uint64_t>(b, c.end_time);
      put<uint64_t>(b, c.chunk_start);
      put<uint64_t>(b, c.chunk_length);
      std::string map;
      for (const auto& [channel, off] : c.message_index_offsets) {
        put<uint16_t>(map, channel);
        put<uint64_t>(map, off);
      }
      put_string(b, map);
      put<uint64_t>(b, c.message_index_length);
      put_string(b, options_.compression == McapCompression::kNone ? "" : compression_name(options_.compression));
      put<uint64_t>(b, c.compressed_size);
      put<uint64_t>(b, c.uncompressed_size);
      s += record(kChunkIndex, b);
    }
    group(kChunkIndex, s);

    const uint64_t summary_offset_start = summary_start + summary.size();
    for (const auto& [op, start, length] : groups) {
      std::string b;
      put<uint8_t>(b, op);
      put<uint64_t>(b, start);
      put<uint64_t>(b, length);
      summary += record(kSummaryOffset, b);
    }
    // Footer: the summary CRC covers the summary, the summary offsets and the footer up to this field.
    std::string footer;
    put<uint8_t>(footer, kFooter);
    put<uint64_t>(footer, 8 + 8 + 4);
    put<uint64_t>(footer, summary_start);
    put<uint64_t>(footer, summary_offset_start);
    summary += footer;
    put<uint32_t>(summary, crc32(summary.data(), summary.size()));
    summary.append(kMagic, kMagicSize);
    write_raw(summary);
  } catch (...) {
    std::fclose(f);
    file_ = nullptr;
    throw;
  }
  file_ = nullptr;
  const bool flushed = std::fflush(f) == 0 && (!options_.fsync_chunks || ::fsync(fileno(f)) == 0);
  const int err = errno;
  if (std::fclose(f) != 0 || !flushed) throw std::system_error(err, std::generic_category(), "close '" + path_ + "'");
}
}  // namespace mavstack::recorder
