// Writes CDR fixtures for check_foxglove.mjs: for every topic type in msg::type_table(), a sample with
// distinct, non-default values in every field, serialized by the type's Fast DDS TopicDataType.
//
//   foxglove_cdr_fixtures DIR
//     DIR/<Type>.cdr      payload bytes as Fast DDS puts them on the wire (encapsulation header + CDR body)
//     DIR/<Type>.json     the values put into the sample (64-bit integers as decimal strings: JSON numbers
//                         lose precision above 2^53; doubles with 17 significant digits, so they round-trip)
//     DIR/<family>.idl    msg::self_contained_idl(family), the schema Foxglove gets (header.idl too)
//     DIR/manifest.json   [{"type": ..., "family": ...}] for every entry of type_table()
//
// The fields of each type are listed once, in tests/support/sample_fields.hpp; the same list fills the sample
// and writes the JSON,
// and the checker compares the JSON's keys with what Foxglove decodes, so a field missing here fails there.
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <array>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "mavstack/msg/control.h"
#include "mavstack/msg/header.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/trajectory.h"
#include "mavstack/msg/type_table.hpp"
#include "sample_fields.hpp"

namespace fs = std::filesystem;
using namespace mavstack::msg;
using mavstack::test::Filler;
using mavstack::test::die;
using mavstack::test::fields;

namespace {

// ---- JSON of the sample's values ----
struct JsonWriter {
  std::string out;
  bool first = true;

  template <class T> void operator()(const char* name, T& x) {
    if (!first) out += ',';
    first = false;
    out += '"';
    out += name;
    out += "\":";
    write(x);
  }

  void write(double d) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", d);
    out += buf;
  }
  void write(uint64_t x) { out += '"' + std::to_string(x) + '"'; }
  void write(uint32_t x) { out += std::to_string(x); }
  void write(uint16_t x) { out += std::to_string(x); }
  void write(uint8_t x) { out += std::to_string(x); }
  void write(bool b) { out += b ? "true" : "false"; }
  void write(StatusLevel e) { out += std::to_string(static_cast<uint32_t>(e)); }
  void write(OptimizedDerivative e) { out += std::to_string(static_cast<uint32_t>(e)); }
  template <size_t N> void write(eprosima::fastrtps::fixed_string<N>& s) {
    out += '"';
    for (const char* p = s.c_str(); *p != '\0'; ++p) {
      const unsigned char c = static_cast<unsigned char>(*p);
      if (c == '"' || c == '\\') {
        out += '\\';
        out += static_cast<char>(c);
      } else if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out += buf;
      } else {
        out += static_cast<char>(c);
      }
    }
    out += '"';
  }
  template <class C> void write_list(C& c) {
    out += '[';
    bool f = true;
    for (auto&& e : c) {
      if (!f) out += ',';
      f = false;
      write(e);
    }
    out += ']';
  }
  template <class T, size_t N> void write(std::array<T, N>& a) { write_list(a); }
  template <class T> void write(std::vector<T>& v) {
    if constexpr (std::is_same_v<T, bool>) {
      static_assert(!std::is_same_v<T, bool>, "no sequence<boolean> in the IDL yet");
    } else {
      write_list(v);
    }
  }
  template <class T> std::enable_if_t<std::is_class_v<T>> write(T& s) {
    const bool saved = first;
    first = true;
    out += '{';
    fields(*this, s);
    out += '}';
    first = saved;
  }
};

void write_file(const fs::path& p, const void* data, size_t size) {
  std::ofstream f(p, std::ios::binary);
  f.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!f) die("cannot write " + p.string());
}
void write_file(const fs::path& p, const std::string& text) { write_file(p, text.data(), text.size()); }

template <class T> void emit(const TypeEntry& entry, uint64_t seed, const fs::path& dir, const std::string& short_name) {
  T sample;
  Filler filler{seed, {}};
  fields(filler, sample);
  JsonWriter json;
  json.write(sample);

  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> ts(entry.create_type_support());
  if (ts->getName() != std::string(entry.name)) die(std::string("type support name ") + ts->getName() + " for " + entry.name);
  const uint32_t size = ts->getSerializedSizeProvider(&sample)();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);
  if (!ts->serialize(&sample, &payload)) die(std::string("serialize failed for ") + entry.name);

  write_file(dir / (short_name + ".cdr"), payload.data, payload.length);
  write_file(dir / (short_name + ".json"), json.out + "\n");
}

struct Fixture {
  const char* name;
  void (*emit)(const TypeEntry&, uint64_t, const fs::path&, const std::string&);
};
#define FIXTURE(T) Fixture{"mavstack::msg::" #T, &emit<T>}
const Fixture k_fixtures[] = {
    FIXTURE(ImuSample),         FIXTURE(PoseMeasurement), FIXTURE(RotorSpeeds),       FIXTURE(GroundTruth),
    FIXTURE(VehicleState),      FIXTURE(RateThrustCommand), FIXTURE(AngularAccelThrust), FIXTURE(RotorCommand),
    FIXTURE(RotorFailureSet),   FIXTURE(Trajectory),      FIXTURE(TrajectoryRequest), FIXTURE(TrajectoryReply),
    FIXTURE(ComponentStatus),   FIXTURE(ResetRequest), FIXTURE(ControllerReference), FIXTURE(FlightPhase),
};
#undef FIXTURE

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: foxglove_cdr_fixtures OUTPUT_DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);

  std::string manifest = "[\n";
  std::set<std::string> families{"header"};  // no topic type of its own, but every family includes it
  write_file(dir / "header.idl", self_contained_idl("header"));
  uint64_t seed = 1;
  for (const TypeEntry& entry : type_table()) {
    const Fixture* fixture = nullptr;
    for (const Fixture& f : k_fixtures) {
      if (std::string(f.name) == entry.name) fixture = &f;
    }
    if (fixture == nullptr) die(std::string("no fixture for ") + entry.name + ": add one to cdr_fixtures.cpp");
    std::string short_name = entry.name;
    short_name = short_name.substr(short_name.rfind(':') + 1);
    fixture->emit(entry, seed, dir, short_name);
    seed += 1000;

    if (families.insert(entry.idl_family).second) {
      const std::string idl = self_contained_idl(entry.idl_family);
      if (idl.empty()) die(std::string("no IDL for family ") + entry.idl_family);
      write_file(dir / (std::string(entry.idl_family) + ".idl"), idl);
    }
    manifest += std::string(manifest.size() > 2 ? ",\n" : "") + "  {\"type\": \"" + entry.name + "\", \"family\": \"" +
                entry.idl_family + "\"}";
  }
  write_file(dir / "manifest.json", manifest + "\n]\n");
  std::cout << "wrote " << type_table().size() << " fixtures to " << dir.string() << "\n";
  return 0;
}
