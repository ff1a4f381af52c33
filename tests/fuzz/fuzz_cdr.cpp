// libFuzzer harness: CDR decoding of every topic type (deserialize_cdr, idl/src/type_table.cpp). Byte 0
// picks the type, the rest is the sample as recorded (encapsulation header + CDR). Whatever decodes must
// encode again (serialize_cdr), and that encoding is a fixed point: it decodes, and encodes to the same bytes.
// (The input itself need not come back byte for byte: padding, bool bytes and the byte order are free.)
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_input.hpp"
#include "mavstack/msg/type_table.hpp"

namespace {
using mavstack::msg::TypeEntry;

struct Sample {
  explicit Sample(const TypeEntry& t) : type(t), data(t.create_sample()) {}
  ~Sample() { type.destroy_sample(data); }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  const TypeEntry& type;
  void* data;
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return -1;
  const auto& table = mavstack::msg::type_table();
  const TypeEntry& type = table[data[0] % table.size()];
  Sample first(type);
  if (!mavstack::msg::deserialize_cdr(type, data + 1, size - 1, first.data)) return 0;
  const std::vector<std::uint8_t> encoded = mavstack::msg::serialize_cdr(type, first.data);
  MAVSTACK_FUZZ_CHECK(!encoded.empty(), "%s: a decoded sample does not encode", type.name);
  Sample second(type);
  MAVSTACK_FUZZ_CHECK(mavstack::msg::deserialize_cdr(type, encoded.data(), encoded.size(), second.data),
                      "%s: its own encoding (%zu bytes) does not decode", type.name, encoded.size());
  const std::vector<std::uint8_t> again = mavstack::msg::serialize_cdr(type, second.data);
  MAVSTACK_FUZZ_CHECK(again == encoded, "%s: encoding %zu bytes, decoded and encoded again: %zu bytes, different",
                      type.name, encoded.size(), again.size());
  return 0;
}
