#pragma once
// Test support: deterministic samples with distinct, non-default values in every field of every topic
// type, and their CDR bytes (what Fast DDS puts on the wire), so tests can compare whole samples.
#include <cstdint>
#include <memory>
#include <vector>

#include "mavstack/msg/type_table.hpp"

namespace mavstack::test {
/// A sample of `type` owned by its type support; deleted with it.
class AnySample {
 public:
  explicit AnySample(const msg::TypeEntry& type);
  ~AnySample();
  AnySample(const AnySample&) = delete;
  AnySample& operator=(const AnySample&) = delete;
  void* get() { return data_; }
  const void* get() const { return data_; }
  const msg::TypeEntry& type() const { return type_; }

 private:
  const msg::TypeEntry& type_;
  struct Support;
  std::unique_ptr<Support> support_;
  void* data_;
};

/// Fills every field of `sample` (of `type`) from `seed`; different seeds give different values.
void fill_sample(const msg::TypeEntry& type, void* sample, std::uint64_t seed);
/// Encapsulation header + CDR body, as serialized by the type's Fast DDS TopicDataType.
std::vector<std::uint8_t> cdr_bytes(const msg::TypeEntry& type, const void* sample);
}  // namespace mavstack::test
