#include "mavstack/recorder/mcap_reader.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "mcap_compression.hpp"

namespace mavstack::recorder {
namespace {
constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::uint8_t kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06;

// Little-endian field reader over one record body; a short body throws and ends the reading there.
struct Cursor {
  const std::uint8_t* p;
  const std::uint8_t* end;
  template <class T>
  T get() {
    if (static_cast<std::size_t>(end - p) < sizeof(T)) throw std::out_of_range("record too short");
    T v;
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = get<std::uint32_t>();
    if (static_cast<std::size_t>(end - p) < n) throw std::out_of_range("string too long");
    std::string s(reinterpret_cast<const char*>(p), n);
    p += n;
    return s;
  }
};

struct State {
  std::map<std::uint16_t, std::string> schemas;                                 // id -> name
  std::map<std::uint16_t, std::pair<std::string, std::uint16_t>> channels;     // id -> topic, schema
  std::uint64_t count{0};
};

// Records in [p, end); returns false at a truncated record.
bool read_records(const std::uint8_t* p, const std::uint8_t* end, State* st,
                  const std::function<void(const McapMessage&)>& on_message) {
  while (static_cast<std::size_t>(end - p) >= 9) {
    const std::uint8_t op = *p;
    std::uint64_t len;
    std::memcpy(&len, p + 1, 8);
    p += 9;
    if (static_cast<std::uint64_t>(end - p) < len) return false;
    Cursor c{p, p + len};
    if (op == kSchema) {
      const auto id = c.get<std::uint16_t>();
      st->schemas[id] = c.str();
    } else if (op == kChannel) {
      const auto id = c.get<std::uint16_t>();
      const auto schema = c.get<std::uint16_t>();
      st->channels[id] = {c.str(), schema};
    } else if (op == kMessage) {
      McapMessage m;
      const auto channel = c.get<std::uint16_t>();
      c.get<std::uint32_t>();  // sequence
      m.log_time_ns = c.get<std::uint64_t>();
      m.publish_time_ns = c.get<std::uint64_t>();
      m.data.assign(c.p, c.end);
      if (auto it = st->channels.find(channel); it != st->channels.end()) {
        m.topic = it->second.first;
        m.schema_name = st->schemas.count(it->second.second) ? st->schemas[it->second.second] : std::string();
      }
      on_message(m);
      ++st->count;
    } else if (op == kChunk) {
      c.get<std::uint64_t>();  // message start time
      c.get<std::uint64_t>();  // message end time
      const auto uncompressed_size = c.get<std::uint64_t>();
      c.get<std::uint32_t>();  // uncompressed crc
      const std::string compression = c.str();
      const auto n = c.get<std::uint64_t>();
      if (static_cast<std::uint64_t>(c.end - c.p) < n) return false;
      if (compression.empty()) {
        if (!read_records(c.p, c.p + n, st, on_message)) return false;
      } else {
        std::string records;  // this chunk's own buffer: nested reading keeps no pointer into it afterwards
        detail::decompress_chunk(compression, c.p, n, uncompressed_size, &records);
        const auto* r = reinterpret_cast<const std::uint8_t*>(records.data());
        if (!read_records(r, r + records.size(), st, on_message)) return false;
      }
    }
    p += len;
  }
  return true;
}
}  // namespace

std::uint64_t read_mcap(const std::string& path, const std::function<void(const McapMessage&)>& on_message) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 8) != 0) throw std::runtime_error(path + ": not an MCAP file");
  State st;
  try {
    read_records(bytes.data() + 8, bytes.data() + bytes.size(), &st, on_message);
  } catch (const std::out_of_range&) {
    // A damaged record ends the reading; what came before stands.
  }
  return st.count;
}
}  // namespace mavstack::recorder
