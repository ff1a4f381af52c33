#pragma once
// Every topic type once, type-erased, so that the DDS runtime, the recorder and the tools handle any
// mavstack message without including Fast DDS headers (they cost seconds per translation unit).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace mavstack::msg {
class StampHeader;

struct TypeEntry {
  const char* name;        // fully qualified IDL name, e.g. "mavstack::msg::ImuSample"
  const char* idl_family;  // the idl/mavstack/msg/<family>.idl that defines it
  eprosima::fastdds::dds::TopicDataType* (*create_type_support)();  // caller owns (TypeSupport takes it)
  const StampHeader& (*header_of)(const void* sample);
  StampHeader& (*mutable_header_of)(void* sample);
  void* (*create_sample)();              // a default-constructed sample; free it with destroy_sample
  void (*destroy_sample)(void* sample);
  void* (*copy_sample)(const void* sample);  // a copy; free it with destroy_sample
};

/// All topic types, in IDL order.
const std::vector<TypeEntry>& type_table();
/// nullptr if unknown.
const TypeEntry* find_type(std::string_view name);
/// Compile-time lookup; specialized for every topic type in type_table.cpp (a link error otherwise).
template <class T>
const TypeEntry& type_entry();

/// Decodes CDR bytes (with their 4-byte encapsulation header, as recorded) into `sample` of `type`;
/// false if they do not decode, are longer than the type's largest sample, or a sequence is longer than
/// its IDL bound (checked before allocating for Trajectory.segments, whose elements are 424 bytes).
bool deserialize_cdr(const TypeEntry& type, const std::uint8_t* data, std::size_t size, void* sample);

/// CDR bytes of `sample` (with the 4-byte encapsulation header), as Fast DDS puts them on the wire.
std::vector<std::uint8_t> serialize_cdr(const TypeEntry& type, const void* sample);

/// Self-contained IDL for one family: header.idl and the family's text with preprocessor lines
/// removed, as Foxglove's OMG IDL parser and MCAP 'omgidl' schemas want it.
std::string self_contained_idl(std::string_view family);
}  // namespace mavstack::msg
