#include "mavstack/recorder/mcap_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "mavstack/recorder/mcap_writer.hpp"
#include "mcap_compression.hpp"

namespace mavstack::recorder {
namespace {
constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;
constexpr std::size_t kRecordHeadSize = 9;  // opcode (uint8) and content length (uint64)
constexpr std::uint8_t kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05,
                       kChunk = 0x06;
// Most bytes one compressed byte can expand to: an lz4 match adds at most 255 bytes per length byte; a zstd
// RLE block is 4 bytes (header and the byte) for at most 128 KiB.
constexpr std::uint64_t kMaxLz4Ratio = 256, kMaxZstdRatio = 32768;

// What ends the reading: a record that is not what the spec says. Caught in read_mcap, never escapes.
struct Damage {
  std::string what;
};

std::string hex(std::uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%02llx", static_cast<unsigned long long>(v));
  return s;
}

// Little-endian fields of one record's content; a field past its end is damage.
struct Cursor {
  const std::uint8_t* p;
  const std::uint8_t* end;
  std::uint64_t left() const { return static_cast<std::uint64_t>(end - p); }
  template <class T>
  T get() {
    if (left() < sizeof(T)) throw Damage{"content too short for its fields"};
    T v;
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    return v;
  }
  const std::uint8_t* bytes(std::uint64_t n) {
    if (left() < n) throw Damage{"a field claims " + std::to_string(n) + " bytes, " + std::to_string(left()) + " left"};
    const std::uint8_t* b = p;
    p += n;
    return b;
  }
  std::string str() {
    const auto n = get<std::uint32_t>();
    return std::string(reinterpret_cast<const char*>(bytes(n)), n);
  }
};

struct Record {
  std::uint8_t op;
  std::uint64_t offset;  // of its opcode, in its container
  Cursor content;
};

// The record at the start of `*in`, which then starts after it. Its length is checked against the bytes left
// in the container before anything is read from it.
Record next_record(Cursor* in, std::uint64_t offset) {
  if (in->left() < kRecordHeadSize) {
    throw Damage{"record at byte " + std::to_string(offset) + " cut short (" + std::to_string(in->left()) +
                 " bytes left, a record header has 9)"};
  }
  const auto op = in->get<std::uint8_t>();
  const auto length = in->get<std::uint64_t>();
  const std::string what = (op == kChunk ? "chunk at byte " : "record at byte ") + std::to_string(offset);
  if (op == 0x00) throw Damage{what + ": opcode 0x00 (zeroed or overwritten bytes)"};
  if (length > in->left()) {
    throw Damage{what + " (opcode " + hex(op) + ") cut short: claims " + std::to_string(length) + " bytes, " +
                 std::to_string(in->left()) + " left"};
  }
  return Record{op, offset, Cursor{in->bytes(length), in->p}};
}

struct State {
  std::map<std::uint16_t, std::string> schemas;                              // id -> name
  std::map<std::uint16_t, std::pair<std::string, std::uint16_t>> channels;  // id -> topic, schema
  std::uint64_t count{0};
};

// Schema, Channel or Message content into `st` or `*message`; true for a message.
bool read_definition_or_message(const Record& r, State* st, McapMessage* message) {
  Cursor c = r.content;
  if (r.op == kSchema) {
    const auto id = c.get<std::uint16_t>();
    st->schemas[id] = c.str();
  } else if (r.op == kChannel) {
    const auto id = c.get<std::uint16_t>();
    const auto schema = c.get<std::uint16_t>();
    st->channels[id] = {c.str(), schema};
  } else if (r.op == kMessage) {
    const auto channel = c.get<std::uint16_t>();
    c.get<std::uint32_t>();  // sequence
    message->log_time_ns = c.get<std::uint64_t>();
    message->publish_time_ns = c.get<std::uint64_t>();
    message->data.assign(c.p, c.end);
    message->topic.clear();
    message->schema_name.clear();
    if (auto it = st->channels.find(channel); it != st->channels.end()) {
      message->topic = it->second.first;
      if (auto s = st->schemas.find(it->second.second); s != st->schemas.end()) message->schema_name = s->second;
    }
    return true;
  }
  return false;
}

// The messages of one chunk into `*out`, all of them or (damage) none: the chunk's records are checked against
// its declared sizes and CRC, and may hold only schemas, channels and messages.
void read_chunk(const Record& chunk, State* st, std::vector<McapMessage>* out) {
  const std::string where = "chunk at byte " + std::to_string(chunk.offset);
  Cursor c = chunk.content;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t crc = 0;
  std::string compression;
  const std::uint8_t* stored = nullptr;
  std::uint64_t stored_size = 0;
  try {
    c.get<std::uint64_t>();  // message start time
    c.get<std::uint64_t>();  // message end time
    uncompressed_size = c.get<std::uint64_t>();
    crc = c.get<std::uint32_t>();
    compression = c.str();
    stored_size = c.get<std::uint64_t>();
    stored = c.bytes(stored_size);
  } catch (const Damage& d) {
    throw Damage{where + ": " + d.what};
  }

  std::string buffer;  // the decompressed records
  const std::uint8_t* records = stored;
  if (compression.empty()) {
    if (uncompressed_size != stored_size) {
      throw Damage{where + ": uncompressed_size " + std::to_string(uncompressed_size) + " but " +
                   std::to_string(stored_size) + " bytes of uncompressed records"};
    }
  } else {
    std::uint64_t ratio = 0;
    if (compression == "lz4") {
      ratio = kMaxLz4Ratio;
    } else if (compression == "zstd") {
      ratio = kMaxZstdRatio;
    } else {
      throw std::runtime_error("unsupported MCAP chunk compression '" + compression + "' (known: lz4, zstd)");
    }
    // Checked before allocating: a claimed size the compressed bytes cannot expand to is a lie.
    const std::uint64_t cap = std::min(kMaxMcapChunkBytes, stored_size > kMaxMcapChunkBytes / ratio
                                                               ? kMaxMcapChunkBytes : stored_size * ratio);
    if (uncompressed_size > cap) {
      throw Damage{where + ": uncompressed_size " + std::to_string(uncompressed_size) + " is more than its " +
                   std::to_string(stored_size) + " " + compression + " bytes can hold (at most " +
                   std::to_string(cap) + ")"};
    }
    try {
      detail::decompress_chunk(compression, stored, stored_size, uncompressed_size, &buffer);
    } catch (const std::runtime_error& e) {
      throw Damage{where + ": " + e.what()};
    }
    records = reinterpret_cast<const std::uint8_t*>(buffer.data());
  }
  if (crc != 0) {  // 0: not computed
    const std::uint32_t actual = crc32(records, uncompressed_size);
    if (actual != crc) {
      throw Damage{where + ": CRC mismatch (records " + hex(actual) + ", chunk says " + hex(crc) + ")"};
    }
  }

  Cursor in{records, records + uncompressed_size};
  while (in.left() > 0) {
    const std::uint64_t offset = static_cast<std::uint64_t>(in.p - records);
    Record r{};
    try {
      r = next_record(&in, offset);
    } catch (const Damage& d) {
      throw Damage{where + ", in its records: " + d.what};
    }
    if (r.op == kChunk) {
      throw Damage{where + ", in its records: chunk at byte " + std::to_string(offset) + " (chunks do not nest)"};
    }
    McapMessage m;
    try {
      if (read_definition_or_message(r, st, &m)) out->push_back(std::move(m));
    } catch (const Damage& d) {
      throw Damage{where + ", in its records: record at byte " + std::to_string(offset) + " (opcode " + hex(r.op) +
                   "): " + d.what};
    }
  }
}
}  // namespace

McapReadResult read_mcap(const std::string& path, const std::function<void(const McapMessage&)>& on_message) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kMagicSize || std::memcmp(bytes.data(), kMagic, kMagicSize) != 0) {
    throw std::runtime_error(path + ": not an MCAP file");
  }
  McapReadResult result;
  result.file_bytes = bytes.size();
  result.good_bytes = kMagicSize;
  State st;
  Cursor file{bytes.data() + kMagicSize, bytes.data() + bytes.size()};
  auto offset = [&] { return static_cast<std::uint64_t>(file.p - bytes.data()); };
  try {
    bool footer = false;
    while (!footer && file.left() > 0) {
      const std::uint64_t start = offset();
      const Record r = next_record(&file, start);
      if (start == kMagicSize && r.op != kHeader) {
        throw Damage{"record at byte 8 (opcode " + hex(r.op) + ") is not the Header the spec puts first"};
      }
      if (r.op == kChunk) {
        std::vector<McapMessage> messages;
        read_chunk(r, &st, &messages);
        for (const McapMessage& m : messages) {
          on_message(m);
          ++st.count;
        }
      } else {
        McapMessage m;
        try {
          if (read_definition_or_message(r, &st, &m)) {
            on_message(m);
            ++st.count;
          }
        } catch (const Damage& d) {
          throw Damage{"record at byte " + std::to_string(start) + " (opcode " + hex(r.op) + "): " + d.what};
        }
      }
      footer = r.op == kFooter;
      result.good_bytes = offset();
    }
    if (!footer) {
      throw Damage{"no footer after the last record (the recording was cut short, e.g. by kill -9)"};
    }
    if (file.left() != kMagicSize || std::memcmp(file.p, kMagic, kMagicSize) != 0) {
      throw Damage{std::to_string(file.left()) + " bytes after the footer are not the closing magic"};
    }
    result.good_bytes = bytes.size();
  } catch (const Damage& d) {
    result.damage = d.what;
  }
  result.messages = st.count;
  return result;
}

std::string damage_warning(const std::string& path, const McapReadResult& result) {
  if (result.damage.empty()) return {};
  return "warning: " + path + ": " + result.damage + " (read " + std::to_string(result.messages) +
         " messages up to byte " + std::to_string(result.good_bytes) + " of " + std::to_string(result.file_bytes) +
         ")";
}
}  // namespace mavstack::recorder
