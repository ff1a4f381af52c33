#pragma once
// The embedded idl/foxglove/*.idl files (gen/foxglove_idl.cpp, written by embed_foxglove_idl.cmake).
namespace mavstack::recorder::foxglove::detail {
struct IdlFile {
  const char* name;  // file name without .idl, = the type it defines, e.g. "FrameTransform"
  const char* text;
};
extern const IdlFile kIdlFiles[];  // ends with {nullptr, nullptr}
}  // namespace mavstack::recorder::foxglove::detail
