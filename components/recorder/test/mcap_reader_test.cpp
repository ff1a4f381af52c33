// read_mcap on damaged and hostile files, built byte by byte from the spec: every one reads without a crash
// up to its last good record, and the damage says what stopped the reading.
#include <gtest/gtest.h>
#include <zstd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "mavstack/recorder/mcap_reader.hpp"
#include "mavstack/recorder/mcap_writer.hpp"

namespace {
using mavstack::recorder::McapMessage;
using mavstack::recorder::McapReadResult;
using Bytes = std::string;

const Bytes kMagic("\x89MCAP0\r\n", 8);
constexpr int kGoodMessages = 3;  // in the first, intact chunk of every file below

template <class T>
void put(Bytes& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((static_cast<uint64_t>(v) >> (8 * i)) & 0xFF));
}
Bytes str(const Bytes& s) {
  Bytes b;
  put<uint32_t>(b, static_cast<uint32_t>(s.size()));
  return b + s;
}
Bytes record(uint8_t op, const Bytes& body, uint64_t length) {
  Bytes r;
  put<uint8_t>(r, op);
  put<uint64_t>(r, length);
  return r + body;
}
Bytes record(uint8_t op, const Bytes& body) { return record(op, body, body.size()); }
Bytes header() { return record(0x01, str("") + str("mcap_reader_test")); }
Bytes footer() {
  Bytes b;
  put<uint64_t>(b, 0);
  put<uint64_t>(b, 0);
  put<uint32_t>(b, 0);
  return record(0x02, b) + kMagic;
}
// Schema 1, channel 0 and `n` messages on it: what a chunk holds.
Bytes messages(int n) {
  Bytes s;
  put<uint16_t>(s, 1);
  Bytes out = record(0x03, s + str("T") + str("omgidl") + str(""));
  Bytes c;
  put<uint16_t>(c, 0);
  put<uint16_t>(c, 1);
  out += record(0x04, c + str("t") + str("cdr") + str(""));
  for (int i = 0; i < n; ++i) {
    Bytes m;
    put<uint16_t>(m, 0);
    put<uint32_t>(m, static_cast<uint32_t>(i + 1));
    put<uint64_t>(m, 1000u + static_cast<uint64_t>(i));
    put<uint64_t>(m, 1000u + static_cast<uint64_t>(i));
    m += "payload";
    out += record(0x05, m);
  }
  return out;
}
Bytes chunk_with(const Bytes& stored, const Bytes& compression, uint64_t uncompressed_size, uint32_t crc) {
  Bytes b;
  put<uint64_t>(b, 1000);
  put<uint64_t>(b, 2000);
  put<uint64_t>(b, uncompressed_size);
  put<uint32_t>(b, crc);
  b += str(compression);
  put<uint64_t>(b, stored.size());
  return record(0x06, b + stored);
}
Bytes chunk(const Bytes& records) {
  return chunk_with(records, "", records.size(), mavstack::recorder::crc32(records.data(), records.size()));
}
Bytes good_start() { return kMagic + header() + chunk(messages(kGoodMessages)); }

struct Read {
  McapReadResult result;
  std::vector<McapMessage> got;
};
Read read_bytes(const Bytes& b) {
  const std::string path = ::testing::TempDir() + "mcap_reader_test.mcap";
  std::ofstream(path, std::ios::binary | std::ios::trunc) << b;
  Read r;
  r.result = mavstack::recorder::read_mcap(path, [&](const McapMessage& m) { r.got.push_back(m); });
  std::remove(path.c_str());
  return r;
}
void expect_good_chunk_only(const Read& r, uint64_t good_bytes) {
  ASSERT_EQ(r.got.size(), static_cast<std::size_t>(kGoodMessages));
  EXPECT_EQ(r.result.messages, static_cast<uint64_t>(kGoodMessages));
  for (int i = 0; i < kGoodMessages; ++i) {
    EXPECT_EQ(r.got[static_cast<std::size_t>(i)].topic, "t");
    EXPECT_EQ(r.got[static_cast<std::size_t>(i)].log_time_ns, 1000u + static_cast<uint64_t>(i));
  }
  EXPECT_EQ(r.result.good_bytes, good_bytes);
}

// A file as the spec has it reads whole, with no damage and no warning.
TEST(McapReader, IntactFileHasNoDamage) {
  const Read r = read_bytes(good_start() + footer());
  EXPECT_EQ(r.result.damage, "");
  EXPECT_EQ(mavstack::recorder::damage_warning("f.mcap", r.result), "");
  EXPECT_EQ(r.got.size(), static_cast<std::size_t>(kGoodMessages));
  EXPECT_EQ(r.result.good_bytes, r.result.file_bytes);
}

// A chunk inside a chunk (once a SIGSEGV) is damage: the chunk holding it is dropped, the ones before stand.
TEST(McapReader, NestedChunkIsRejected) {
  const Bytes start = good_start();
  Bytes inner = chunk(messages(1));
  for (int i = 0; i < 1000; ++i) inner = chunk(inner);  // deep: the old reader recursed once per level
  const Read r = read_bytes(start + inner + footer());
  EXPECT_NE(r.result.damage.find("chunk at byte " + std::to_string(start.size())), std::string::npos) << r.result.damage;
  EXPECT_NE(r.result.damage.find("chunks do not nest"), std::string::npos) << r.result.damage;
  expect_good_chunk_only(r, start.size());
}

// A record that claims more bytes than the file has stops the reading at its start.
TEST(McapReader, RecordLongerThanFileIsDamage) {
  const Bytes start = good_start();
  const Read r = read_bytes(start + record(0x05, "xy", uint64_t{1} << 60));
  EXPECT_NE(r.result.damage.find("record at byte " + std::to_string(start.size()) + " (opcode 0x05) cut short"),
            std::string::npos) << r.result.damage;
  expect_good_chunk_only(r, start.size());
}

// A zstd chunk claiming 1 TB uncompressed is refused before anything is allocated.
TEST(McapReader, HugeUncompressedSizeIsRefusedBeforeAllocating) {
  const Bytes start = good_start();
  const Bytes records = messages(2);
  Bytes z(ZSTD_compressBound(records.size()), '\0');
  z.resize(ZSTD_compress(z.data(), z.size(), records.data(), records.size(), 3));
  const Read r = read_bytes(start + chunk_with(z, "zstd", uint64_t{1} << 40, 0) + footer());
  EXPECT_NE(r.result.damage.find("uncompressed_size 1099511627776 is more than"), std::string::npos) << r.result.damage;
  expect_good_chunk_only(r, start.size());
}

// A chunk whose records do not match its CRC is dropped whole.
TEST(McapReader, BadChunkCrcIsDamage) {
  const Bytes start = good_start();
  const Bytes records = messages(2);
  const uint32_t crc = mavstack::recorder::crc32(records.data(), records.size());
  const Read r = read_bytes(start + chunk_with(records, "", records.size(), crc ^ 1u) + footer());
  EXPECT_NE(r.result.damage.find("chunk at byte " + std::to_string(start.size()) + ": CRC mismatch"), std::string::npos)
      << r.result.damage;
  expect_good_chunk_only(r, start.size());
}

// Garbage after the magic: no messages, and the damage names the first record.
TEST(McapReader, GarbageAfterMagicIsDamage) {
  const Read r = read_bytes(kMagic + Bytes("\x42garbage that is not a record at all", 36));
  EXPECT_EQ(r.got.size(), 0u);
  EXPECT_NE(r.result.damage.find("record at byte 8"), std::string::npos) << r.result.damage;
  EXPECT_EQ(r.result.good_bytes, 8u);
  const std::string w = mavstack::recorder::damage_warning("f.mcap", r.result);
  EXPECT_EQ(w.rfind("warning: f.mcap: record at byte 8", 0), 0u) << w;
  EXPECT_NE(w.find("(read 0 messages up to byte 8 of 44)"), std::string::npos) << w;
}

// A torn last chunk (kill -9 mid-write) is dropped; the warning says where the good part ends.
TEST(McapReader, TornLastChunkIsDamage) {
  const Bytes start = good_start();
  const Bytes torn = chunk(messages(5));
  const Read r = read_bytes(start + torn.substr(0, torn.size() / 2));
  EXPECT_NE(r.result.damage.find("chunk at byte " + std::to_string(start.size()) + " (opcode 0x06) cut short"),
            std::string::npos) << r.result.damage;
  expect_good_chunk_only(r, start.size());
}

// A file that ends after a complete chunk but without a footer says so.
TEST(McapReader, MissingFooterIsDamage) {
  const Bytes start = good_start();
  const Read r = read_bytes(start);
  EXPECT_NE(r.result.damage.find("no footer"), std::string::npos) << r.result.damage;
  expect_good_chunk_only(r, start.size());
}

// Zeroed bytes where a record should start (a file system's hole after a crash) are damage, not a loop.
TEST(McapReader, ZeroedTailIsDamage) {
  const Bytes start = good_start();
  const Read r = read_bytes(start + Bytes(4096, '\0'));
  EXPECT_NE(r.result.damage.find("opcode 0x00"), std::string::npos) << r.result.damage;
  expect_good_chunk_only(r, start.size());
}
}  // namespace
