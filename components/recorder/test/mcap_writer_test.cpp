// McapWriter against a small MCAP reader written here from the spec (independent of the writer's code):
// records, chunk contents, message indexes, chunk indexes, statistics, summary offsets, CRCs, and a file
// cut mid-chunk (what kill -9 leaves) that still yields every message of its complete chunks; each with
// uncompressed, lz4 and zstd chunks. read_mcap (mav report's reader) reads the same messages back.
#include <gtest/gtest.h>
#include <lz4frame.h>
#include <unistd.h>
#include <zstd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mavstack/recorder/mcap_reader.hpp"
#include "mavstack/recorder/mcap_writer.hpp"

namespace {
using mavstack::recorder::McapCompression;
using mavstack::recorder::McapWriter;
using mavstack::recorder::McapWriterOptions;
using Bytes = std::string;

const Bytes kMagic("\x89MCAP0\r\n", 8);

uint32_t ref_crc32(const Bytes& s) {  // bitwise, no table: a second implementation
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

struct Cursor {
  const Bytes& b;
  std::size_t pos = 0, end;
  explicit Cursor(const Bytes& bytes, std::size_t p = 0, std::size_t e = std::string::npos)
      : b(bytes), pos(p), end(e == std::string::npos ? bytes.size() : e) {}
  bool has(std::size_t n) const { return pos + n <= end; }
  uint64_t uint(int n) {
    if (!has(static_cast<std::size_t>(n))) throw std::out_of_range("truncated");
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(b[pos + i])) << (8 * i);
    pos += static_cast<std::size_t>(n);
    return v;
  }
  Bytes bytes(std::size_t n) {
    if (!has(n)) throw std::out_of_range("truncated");
    Bytes s = b.substr(pos, n);
    pos += n;
    return s;
  }
  Bytes str() { return bytes(uint(4)); }
};

struct Record {
  int op;
  std::size_t start;     // offset of the opcode
  std::size_t body;      // offset of the content
  std::size_t length;    // content length
};

// Records from `pos` while complete ones remain, stopping after the Footer.
std::vector<Record> records(const Bytes& b, std::size_t pos, std::size_t end) {
  std::vector<Record> out;
  Cursor c(b, pos, end);
  while (c.has(9)) {
    const std::size_t start = c.pos;
    const int op = static_cast<int>(c.uint(1));
    const uint64_t len = c.uint(8);
    if (!c.has(len)) break;  // cut mid-record
    out.push_back({op, start, c.pos, len});
    c.pos += len;
    if (op == 0x02) break;
  }
  return out;
}

struct Message {
  uint16_t channel;
  uint32_t sequence;
  uint64_t log_time, publish_time;
  Bytes data;
};
Message parse_message(const Bytes& b, const Record& r) {
  Cursor c(b, r.body, r.body + r.length);
  Message m;
  m.channel = static_cast<uint16_t>(c.uint(2));
  m.sequence = static_cast<uint32_t>(c.uint(4));
  m.log_time = c.uint(8);
  m.publish_time = c.uint(8);
  m.data = b.substr(c.pos, r.body + r.length - c.pos);
  return m;
}

// The spec's decompression, called directly on the libraries (one-shot zstd, a frame of lz4).
Bytes decompress(const Bytes& compression, const Bytes& stored, uint64_t size) {
  if (compression.empty()) return stored;
  Bytes out(size, '\0');
  if (compression == "zstd") {
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), stored.data(), stored.size());
    if (ZSTD_isError(n) || n != size) throw std::runtime_error("zstd chunk does not decompress");
  } else if (compression == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION);
    std::size_t out_n = out.size(), in_n = stored.size();
    const std::size_t rest = LZ4F_decompress(ctx, out.data(), &out_n, stored.data(), &in_n, nullptr);
    LZ4F_freeDecompressionContext(ctx);
    if (LZ4F_isError(rest) || rest != 0 || out_n != size) throw std::runtime_error("lz4 chunk does not decompress");
  } else {
    throw std::runtime_error("unknown compression " + compression);
  }
  return out;
}

struct Chunk {
  uint64_t start_time, end_time, uncompressed_size;
  uint32_t crc;
  Bytes compression;
  uint64_t stored_size;  // of the records as stored (compressed)
  Bytes records;         // uncompressed
};
Chunk parse_chunk(const Bytes& b, const Record& r) {
  Cursor c(b, r.body, r.body + r.length);
  Chunk k;
  k.start_time = c.uint(8);
  k.end_time = c.uint(8);
  k.uncompressed_size = c.uint(8);
  k.crc = static_cast<uint32_t>(c.uint(4));
  k.compression = c.str();
  const Bytes stored = c.bytes(c.uint(8));
  k.stored_size = stored.size();
  k.records = decompress(k.compression, stored, k.uncompressed_size);
  return k;
}

// MCAP's name of a compression in Chunk and ChunkIndex records.
Bytes mcap_name(McapCompression c) {
  return c == McapCompression::kNone ? "" : mavstack::recorder::compression_name(c);
}

class McapWriterCompressed : public ::testing::TestWithParam<McapCompression> {};
INSTANTIATE_TEST_SUITE_P(Compression, McapWriterCompressed,
                         ::testing::Values(McapCompression::kNone, McapCompression::kLz4, McapCompression::kZstd),
                         [](const ::testing::TestParamInfo<McapCompression>& param) {
                           return std::string(mavstack::recorder::compression_name(param.param));
                         });

// Stream reading, as a reader of a crashed recording would: every message of every complete chunk, with a
// check that its channel (and the channel's schema) appeared earlier in the same chunk.
std::vector<Message> stream_messages(const Bytes& b, int* complete_chunks = nullptr) {
  std::vector<Message> out;
  int chunks = 0;
  for (const Record& r : records(b, 8, b.size())) {
    if (r.op != 0x06) continue;
    ++chunks;
    const Chunk k = parse_chunk(b, r);
    std::map<uint16_t, bool> schemas, channels;
    for (const Record& in : records(k.records, 0, k.records.size())) {
      Cursor c(k.records, in.body, in.body + in.length);
      if (in.op == 0x03) schemas[static_cast<uint16_t>(c.uint(2))] = true;
      if (in.op == 0x04) {
        const auto id = static_cast<uint16_t>(c.uint(2));
        EXPECT_TRUE(schemas[static_cast<uint16_t>(c.uint(2))]) << "channel " << id << " before its schema";
        channels[id] = true;
      }
      if (in.op == 0x05) {
        out.push_back(parse_message(k.records, in));
        EXPECT_TRUE(channels[out.back().channel]) << "message before its channel in the chunk";
      }
    }
  }
  if (complete_chunks) *complete_chunks = chunks;
  return out;
}

Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp_path(const char* name) {
  return std::string(::testing::TempDir()) + "/" + name + "_" + std::to_string(::getpid()) + ".mcap";
}

Bytes payload(int channel, int i) {
  Bytes p("\x00\x01\x00\x00", 4);  // like a CDR_LE sample
  p += "ch" + std::to_string(channel) + "#" + std::to_string(i);
  p.append(static_cast<std::size_t>(i % 37), static_cast<char>('a' + i % 26));
  return p;
}

// Writes 2 channels (sharing no schema) x n messages, 1 ms apart, with small chunks.
struct Written {
  std::vector<Message> messages;  // in write order, sequence filled in
};
Written write_sample_file(McapWriter& w, int n) {
  Written out;
  const uint16_t s1 = w.add_schema("mavstack::msg::ImuSample", "omgidl", "module a { struct ImuSample { long x; }; };");
  const uint16_t s2 = w.add_schema("mavstack::msg::VehicleState", "omgidl", "module a { struct VehicleState { long y; }; };");
  const uint16_t c1 = w.add_channel(s1, "mavstack/imu", "cdr", {{"topic_key", "imu"}});
  const uint16_t c2 = w.add_channel(s2, "mavstack/vehicle_state", "cdr");
  std::map<uint16_t, uint32_t> seq;
  for (int i = 0; i < n; ++i) {
    for (uint16_t c : {c1, c2}) {
      const Bytes p = payload(c, i);
      const uint64_t t = 1'700'000'000'000'000'000ull + static_cast<uint64_t>(i) * 1'000'000ull + c;
      w.write_message(c, t, t - 500, p.data(), p.size());
      out.messages.push_back({c, ++seq[c], t, t - 500, p});
    }
  }
  return out;
}

// write_sample_file with 500 messages per channel in 4 KB chunks of compression `c`, closed.
struct WrittenFile {
  Written written;
  uint64_t bytes_written{0}, uncompressed_chunk_bytes{0};  // the writer's counts
};
WrittenFile write_small_chunks(const std::string& path, McapCompression c) {
  McapWriterOptions opt;
  opt.chunk_size_bytes = 4096;
  opt.compression = c;
  McapWriter w(path, opt);
  WrittenFile out;
  out.written = write_sample_file(w, 500);
  w.close();
  out.bytes_written = w.bytes_written();
  out.uncompressed_chunk_bytes = w.uncompressed_chunk_bytes();
  return out;
}

void expect_same(const std::vector<Message>& want, const std::vector<Message>& got, std::size_t count) {
  ASSERT_GE(want.size(), count);
  ASSERT_EQ(got.size(), count);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(got[i].channel, want[i].channel) << i;
    EXPECT_EQ(got[i].sequence, want[i].sequence) << i;
    EXPECT_EQ(got[i].log_time, want[i].log_time) << i;
    EXPECT_EQ(got[i].publish_time, want[i].publish_time) << i;
    EXPECT_EQ(got[i].data, want[i].data) << i;
  }
}

TEST(Crc32, KnownValue) {
  EXPECT_EQ(mavstack::recorder::crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(mavstack::recorder::crc32("6789", 4, mavstack::recorder::crc32("12345", 5)), 0xCBF43926u);
}

// Whatever the compression, the file has the spec's layout and the summary indexes every message.
TEST_P(McapWriterCompressed, CompleteFileHasIndexedChunksAndSummary) {
  const std::string path = temp_path("complete");
  const Written written = write_small_chunks(path, GetParam()).written;
  const Bytes b = read_file(path);
  std::remove(path.c_str());
  ASSERT_GT(b.size(), 16u);
  EXPECT_EQ(b.substr(0, 8), kMagic);
  EXPECT_EQ(b.substr(b.size() - 8), kMagic);

  const auto recs = records(b, 8, b.size() - 8);
  ASSERT_FALSE(recs.empty());
  // Header: empty profile.
  ASSERT_EQ(recs.front().op, 0x01);
  {
    Cursor c(b, recs.front().body, recs.front().body + recs.front().length);
    EXPECT_EQ(c.str(), "");
    EXPECT_EQ(c.str(), "mavstack-recorder");
  }
  ASSERT_EQ(recs.back().op, 0x02);
  ASSERT_EQ(recs.back().start + 9 + 20 + 8, b.size()) << "footer is the last record before the magic";

  // Data section: chunks, each followed by its message indexes, then DataEnd with the CRC of what precedes.
  std::vector<const Record*> chunk_recs;
  std::size_t data_end = 0;
  for (const Record& r : recs) {
    if (r.op == 0x06) chunk_recs.push_back(&r);
    if (r.op == 0x0F) {
      data_end = r.start;
      Cursor c(b, r.body);
      EXPECT_EQ(c.uint(4), ref_crc32(b.substr(0, r.start)));
      break;
    }
    EXPECT_TRUE(r.op == 0x01 || r.op == 0x06 || r.op == 0x07) << "unexpected op " << r.op << " in the data section";
  }
  ASSERT_GT(data_end, 0u);
  ASSERT_GE(chunk_recs.size(), 10u) << "4 KiB chunks for ~50 KiB of messages";
  for (const Record* r : chunk_recs) {
    const Chunk k = parse_chunk(b, *r);
    EXPECT_EQ(k.compression, mcap_name(GetParam()));
    EXPECT_EQ(k.uncompressed_size, k.records.size());
    EXPECT_EQ(k.crc, ref_crc32(k.records)) << "CRC of the uncompressed records";
    if (GetParam() != McapCompression::kNone) {
      EXPECT_LT(k.stored_size, k.records.size()) << "repetitive payloads shrink";
    }
  }
  expect_same(written.messages, stream_messages(b), written.messages.size());

  // Footer -> summary offsets -> groups; summary CRC.
  Cursor f(b, recs.back().body);
  const uint64_t summary_start = f.uint(8), summary_offset_start = f.uint(8);
  const uint32_t summary_crc = static_cast<uint32_t>(f.uint(4));
  EXPECT_EQ(summary_start, data_end + 9 + 4);
  EXPECT_EQ(summary_crc, ref_crc32(b.substr(summary_start, recs.back().start + 9 + 16 - summary_start)));
  std::map<int, std::vector<Record>> groups;
  for (const Record& r : records(b, summary_offset_start, recs.back().start)) {
    ASSERT_EQ(r.op, 0x0E);
    Cursor c(b, r.body);
    const int op = static_cast<int>(c.uint(1));
    const uint64_t start = c.uint(8), length = c.uint(8);
    for (const Record& g : records(b, start, start + length)) {
      EXPECT_EQ(g.op, op);
      groups[op].push_back(g);
    }
  }
  EXPECT_EQ(groups[0x03].size(), 2u);
  ASSERT_EQ(groups[0x04].size(), 2u);
  {
    Cursor c(b, groups[0x04][0].body);
    EXPECT_EQ(c.uint(2), 0u);
    EXPECT_EQ(c.uint(2), 1u);
    EXPECT_EQ(c.str(), "mavstack/imu");
    EXPECT_EQ(c.str(), "cdr");
    const Bytes map = c.str();
    Cursor m(map);
    EXPECT_EQ(m.str(), "topic_key");
    EXPECT_EQ(m.str(), "imu");
  }
  {
    Cursor c(b, groups[0x03][1].body);
    EXPECT_EQ(c.uint(2), 2u);
    EXPECT_EQ(c.str(), "mavstack::msg::VehicleState");
    EXPECT_EQ(c.str(), "omgidl");
    EXPECT_EQ(c.str(), "module a { struct VehicleState { long y; }; };");
  }
  ASSERT_EQ(groups[0x0B].size(), 1u);
  {
    Cursor c(b, groups[0x0B][0].body);
    EXPECT_EQ(c.uint(8), 1000u);                   // messages
    EXPECT_EQ(c.uint(2), 2u);                      // schemas
    EXPECT_EQ(c.uint(4), 2u);                      // channels
    EXPECT_EQ(c.uint(4), 0u);                      // attachments
    EXPECT_EQ(c.uint(4), 0u);                      // metadata
    EXPECT_EQ(c.uint(4), chunk_recs.size());       // chunks
    EXPECT_EQ(c.uint(8), written.messages.front().log_time);
    EXPECT_EQ(c.uint(8), written.messages.back().log_time);
    const Bytes map = c.str();
    Cursor m(map);
    EXPECT_EQ(m.uint(2), 0u);
    EXPECT_EQ(m.uint(8), 500u);
    EXPECT_EQ(m.uint(2), 1u);
    EXPECT_EQ(m.uint(8), 500u);
  }
  // Chunk indexes point at the chunks; their message indexes point at each channel's messages.
  ASSERT_EQ(groups[0x08].size(), chunk_recs.size());
  std::size_t indexed = 0;
  for (std::size_t i = 0; i < chunk_recs.size(); ++i) {
    const Chunk k = parse_chunk(b, *chunk_recs[i]);
    Cursor c(b, groups[0x08][i].body);
    EXPECT_EQ(c.uint(8), k.start_time);
    EXPECT_EQ(c.uint(8), k.end_time);
    EXPECT_EQ(c.uint(8), chunk_recs[i]->start);
    EXPECT_EQ(c.uint(8), chunk_recs[i]->length + 9);
    const Bytes offsets = c.str();
    const uint64_t index_length = c.uint(8);
    EXPECT_EQ(c.str(), mcap_name(GetParam()));
    EXPECT_EQ(c.uint(8), k.stored_size);     // compressed_size
    EXPECT_EQ(c.uint(8), k.records.size());  // uncompressed_size
    uint64_t seen_length = 0;
    Cursor o(offsets);
    while (o.has(10)) {
      const auto channel = static_cast<uint16_t>(o.uint(2));
      const uint64_t at = o.uint(8);
      const auto mi = records(b, at, b.size());
      ASSERT_FALSE(mi.empty());
      ASSERT_EQ(mi[0].op, 0x07);
      seen_length += mi[0].length + 9;
      Cursor e(b, mi[0].body, mi[0].body + mi[0].length);
      EXPECT_EQ(e.uint(2), channel);
      const uint64_t n = e.uint(4) / 16;
      for (uint64_t j = 0; j < n; ++j) {
        const uint64_t t = e.uint(8), off = e.uint(8);
        const auto rec = records(k.records, off, k.records.size());
        ASSERT_FALSE(rec.empty());
        ASSERT_EQ(rec[0].op, 0x05);
        const Message m = parse_message(k.records, rec[0]);
        EXPECT_EQ(m.channel, channel);
        EXPECT_EQ(m.log_time, t);
        ++indexed;
      }
    }
    EXPECT_EQ(seen_length, index_length);
  }
  EXPECT_EQ(indexed, written.messages.size());
}

// What kill -9 leaves: a file cut inside a chunk yields exactly the messages of the chunks before it.
TEST_P(McapWriterCompressed, FileCutMidChunkKeepsCompleteChunks) {
  const std::string path = temp_path("cut");
  McapWriterOptions opt;
  opt.chunk_size_bytes = 2048;
  opt.compression = GetParam();
  Written written;
  {
    McapWriter w(path, opt);
    written = write_sample_file(w, 300);
  }
  Bytes b = read_file(path);
  std::remove(path.c_str());
  // The offset of the 4th chunk, then cut 100 bytes into it.
  const auto recs = records(b, 8, b.size());
  std::vector<std::size_t> chunk_starts;
  for (const Record& r : recs)
    if (r.op == 0x06) chunk_starts.push_back(r.start);
  ASSERT_GE(chunk_starts.size(), 5u);
  b.resize(chunk_starts[3] + 100);
  int complete = 0;
  const auto got = stream_messages(b, &complete);
  EXPECT_EQ(complete, 3);
  {  // read_mcap too
    const std::string cut_path = temp_path("cut_file");
    std::ofstream(cut_path, std::ios::binary) << b;
    std::size_t n = 0;
    mavstack::recorder::read_mcap(cut_path, [&](const mavstack::recorder::McapMessage& m) {
      ASSERT_LT(n, got.size());
      EXPECT_EQ(Bytes(m.data.begin(), m.data.end()), got[n].data) << n;
      ++n;
    });
    std::remove(cut_path.c_str());
    EXPECT_EQ(n, got.size());
  }
  // Messages of the first three chunks, exactly.
  std::size_t in_three = 0;
  for (const Record& r : recs) {
    if (r.start >= chunk_starts[3]) break;
    if (r.op == 0x06) {
      const Chunk k = parse_chunk(b, r);
      for (const Record& in : records(k.records, 0, k.records.size())) in_three += in.op == 0x05;
    }
  }
  ASSERT_GT(in_three, 0u);
  expect_same(written.messages, got, in_three);
}

// mav report's reader returns every message as written, in order, with topic and schema, compressed or not.
TEST_P(McapWriterCompressed, ReadMcapReadsEveryMessageBack) {
  const std::string path = temp_path("read_back");
  const WrittenFile file = write_small_chunks(path, GetParam());
  const Written& written = file.written;
  if (GetParam() != McapCompression::kNone) {
    EXPECT_LT(file.bytes_written, file.uncompressed_chunk_bytes);
  }
  std::vector<mavstack::recorder::McapMessage> got;
  const uint64_t n =
      mavstack::recorder::read_mcap(path, [&](const mavstack::recorder::McapMessage& m) { got.push_back(m); }).messages;
  std::remove(path.c_str());
  ASSERT_EQ(n, written.messages.size());
  ASSERT_EQ(got.size(), written.messages.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    const Message& want = written.messages[i];
    EXPECT_EQ(got[i].topic, want.channel == 0 ? "mavstack/imu" : "mavstack/vehicle_state") << i;
    EXPECT_EQ(got[i].schema_name, want.channel == 0 ? "mavstack::msg::ImuSample" : "mavstack::msg::VehicleState") << i;
    EXPECT_EQ(got[i].log_time_ns, want.log_time) << i;
    EXPECT_EQ(got[i].publish_time_ns, want.publish_time) << i;
    EXPECT_EQ(Bytes(got[i].data.begin(), got[i].data.end()), want.data) << i;
  }
}

// The CLI's names map to the compressions and back; an unknown name lists the known ones.
TEST(McapCompression, NamesRoundTripAndUnknownIsRejected) {
  for (McapCompression c : {McapCompression::kNone, McapCompression::kLz4, McapCompression::kZstd}) {
    EXPECT_EQ(mavstack::recorder::parse_mcap_compression(mavstack::recorder::compression_name(c)), c);
  }
  try {
    mavstack::recorder::parse_mcap_compression("gzip");
    FAIL() << "gzip accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown compression 'gzip' (known: none, lz4, zstd)");
  }
}

TEST(McapWriter, ChunksReachTheFileWhileStillOpen) {
  // What a kill -9 leaves: nothing after the last closed chunk, no summary, yet every closed chunk reads.
  const std::string path = temp_path("open");
  McapWriterOptions opt;
  opt.chunk_duration_ns = 100'000'000;  // 100 ms of log time per chunk
  McapWriter w(path, opt);
  const uint16_t s = w.add_schema("T", "omgidl", "struct T { long x; };");
  const uint16_t c = w.add_channel(s, "t", "cdr");
  const Bytes p = payload(0, 1);
  for (int i = 0; i < 250; ++i) w.write_message(c, 1'000'000'000ull + i * 1'000'000ull, 0, p.data(), p.size());
  // A chunk closes with the message that makes it span 100 ms: 0..100 ms, 101..201 ms closed, 48 open.
  Bytes b = read_file(path);
  int complete = 0;
  EXPECT_EQ(stream_messages(b, &complete).size(), 202u);
  EXPECT_EQ(complete, 2);
  w.flush_if_older(1'000'000'000ull + 260'000'000ull);  // 58 ms after the open chunk began: stays open
  EXPECT_EQ(stream_messages(read_file(path)).size(), 202u);
  w.flush_if_older(1'000'000'000ull + 400'000'000ull);
  EXPECT_EQ(stream_messages(read_file(path)).size(), 250u);
  w.close();
  b = read_file(path);
  std::remove(path.c_str());
  EXPECT_EQ(b.substr(b.size() - 8), kMagic);
  EXPECT_EQ(stream_messages(b).size(), 250u);
}

TEST(McapWriter, EmptyRecordingIsValid) {
  const std::string path = temp_path("empty");
  {
    McapWriter w(path);
    w.add_channel(w.add_schema("T", "omgidl", "struct T { long x; };"), "t", "cdr");
    w.close();
  }
  const Bytes b = read_file(path);
  std::remove(path.c_str());
  const auto recs = records(b, 8, b.size() - 8);
  ASSERT_GE(recs.size(), 3u);
  EXPECT_EQ(recs.front().op, 0x01);
  EXPECT_EQ(recs[1].op, 0x0F);
  EXPECT_EQ(recs.back().op, 0x02);
}

TEST(McapWriter, RejectsUnknownIds) {
  const std::string path = temp_path("ids");
  McapWriter w(path);
  EXPECT_THROW(w.add_channel(1, "t", "cdr"), std::invalid_argument);
  const uint16_t s = w.add_schema("T", "omgidl", "");
  EXPECT_EQ(s, 1u);
  EXPECT_EQ(w.add_channel(s, "t", "cdr"), 0u);
  EXPECT_THROW(w.write_message(1, 0, 0, "x", 1), std::invalid_argument);
  w.close();
  std::remove(path.c_str());
}

TEST(McapWriter, UnwritablePathThrows) {
  EXPECT_THROW(McapWriter("/nonexistent-dir/x.mcap"), std::system_error);
}
}  // namespace
