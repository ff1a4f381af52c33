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
// The fields of each type are listed once, in fields(); the same list fills the sample and writes the JSON,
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

namespace fs = std::filesystem;
using namespace mavstack::msg;

namespace {

// ---- field lists, one per struct, in IDL order ----
#define F(x) v(#x, s.x())
template <class V> void fields(V& v, StampHeader& s) { F(stamp_ns); F(sample_stamp_ns); F(seq); }
template <class V> void fields(V& v, ImuSample& s) { F(header); F(gyro_B); F(accel_B); }
template <class V> void fields(V& v, PoseMeasurement& s) { F(header); F(p_W); F(q_WB); F(covariance); }
template <class V> void fields(V& v, RotorSpeeds& s) {
  F(header); F(rotor_count); F(speed_raw); F(speed_unit_rad_s); F(speed_rad_s);
}
template <class V> void fields(V& v, GroundTruth& s) {
  F(header); F(p_W); F(v_W); F(a_W); F(q_WB); F(w_B); F(wind_W); F(rotor_speed_rad_s); F(rotor_count); F(landed);
}
template <class V> void fields(V& v, VehicleState& s) {
  F(header); F(p_W); F(v_W); F(q_WB); F(w_B); F(a_W); F(gyro_bias_B); F(accel_bias_B); F(covariance_diag);
  F(status_flags);
}
template <class V> void fields(V& v, RateThrustCommand& s) { F(header); F(w_cmd_B); F(thrust_m_s2); F(status_flags); }
template <class V> void fields(V& v, AngularAccelThrust& s) {
  F(header); F(w_dot_cmd_B); F(thrust_m_s2); F(status_flags);
}
template <class V> void fields(V& v, RotorCommand& s) {
  F(header); F(rotor_count); F(speed_rad_s); F(status_flags); F(attainable_axes);
}
template <class V> void fields(V& v, RotorFailureSet& s) { F(header); F(rotor_count); F(failed); }
template <class V> void fields(V& v, TrajectorySegment& s) {
  F(duration_s); F(coeff_x); F(coeff_y); F(coeff_z); F(coeff_yaw);
}
template <class V> void fields(V& v, Trajectory& s) {
  F(header); F(trajectory_id); F(request_id); F(start_time_ns); F(degree); F(segments);
}
template <class V> void fields(V& v, Waypoint& s) {
  F(p_W); F(yaw); F(v_W); F(a_W); F(j_W); F(s_W); F(fixed_derivatives);
}
template <class V> void fields(V& v, TrajectoryRequest& s) {
  F(header); F(request_id); F(requester); F(waypoints); F(degree); F(optimize); F(v_max); F(a_max); F(j_max);
  F(s_max); F(segment_times); F(start_from_current);
}
template <class V> void fields(V& v, TrajectoryReply& s) {
  F(header); F(request_id); F(accepted); F(reason); F(trajectory_id); F(total_duration_s);
}
template <class V> void fields(V& v, StatusCounter& s) { F(name); F(value); }
template <class V> void fields(V& v, ComponentStatus& s) {
  F(header); F(component_name); F(process_name); F(pid); F(level); F(flags); F(message); F(counters);
}
#undef F

[[noreturn]] void die(const std::string& what) {
  std::cerr << "foxglove_cdr_fixtures: " << what << "\n";
  std::exit(1);
}

// ---- filling: every value comes from a running counter k, so values are distinct within and across types ----
struct Filler {
  uint64_t k;
  std::string path;  // field path, for error messages

  template <class T> void operator()(const char* name, T& x) {
    const std::string saved = path;
    path += std::string(path.empty() ? "" : ".") + name;
    fill(x);
    path = saved;
  }

  void fill(double& d) {
    // Edge cases now and then (signed zero, extremes, subnormal), otherwise non-terminating binary fractions,
    // alternating in sign.
    static constexpr double special[] = {-0.0, 1e300, -2.2250738585072014e-308, 4.9406564584124654e-324,
                                         -1.7976931348623157e308, 0.1};
    const uint64_t i = k++;
    if (i % 11 == 5) {
      d = special[(i / 11) % std::size(special)];
    } else {
      d = (i % 2 ? -1.0 : 1.0) * (static_cast<double>(i) + 1.0 / 3.0) * 1.1;
    }
  }
  // Above 2^53 (not exact as a JS number) and, every other value, above 2^63 (negative if read as int64).
  void fill(uint64_t& x) {
    const uint64_t i = k++;
    x = (i % 2) ? 0xF000000000000000ull + i * 0x10001ull : 1700000000000000000ull + i * 1000003ull;
  }
  void fill(uint32_t& x) { x = 0x80000000u + static_cast<uint32_t>(k++) * 7u; }  // above 2^31
  void fill(uint16_t& x) { x = static_cast<uint16_t>(0x8000u + (k++ % 0x7fff)); }  // above 2^15
  void fill(bool& b) { b = true; ++k; }  // scalar booleans: true (false is the default)
  template <size_t N> void fill(std::array<bool, N>& a) {
    for (size_t i = 0; i < N; ++i) a[i] = (k + i) % 3 != 0;  // both values, N >= 3
    ++k;
  }
  void fill(StatusLevel& e) { e = (k++ % 2) ? STATUS_WARN : STATUS_ERROR; }
  void fill(OptimizedDerivative& e) { e = (k++ % 2) ? OPTIMIZE_JERK : OPTIMIZE_SNAP; }
  template <size_t N> void fill(eprosima::fastrtps::fixed_string<N>& s) {
    // Non-ASCII UTF-8, a quote and a backslash; short bounds are filled up to exactly the bound.
    const std::string leaf = path.substr(path.rfind('.') + 1);
    std::string want = leaf + "#" + std::to_string(k++) + " \xC2\xB5s \"q\" \\ \xC3\xBC";
    if (want.size() > N) die(path + ": test string longer than its bound");
    if (N <= 32) want.resize(N, 'x');
    s = want;
    if (std::string(s.c_str()) != want) die(path + ": bounded string did not keep the value");
  }
  template <class T, size_t N> void fill(std::array<T, N>& a) {
    for (T& e : a) fill(e);
  }
  template <class T> void fill(std::vector<T>& v) {
    v.resize(2 + (k++ % 2));  // 2 or 3 elements
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string saved = path;
      path += "[" + std::to_string(i) + "]";
      fill(v[i]);
      path = saved;
    }
  }
  template <class T> std::enable_if_t<std::is_class_v<T>> fill(T& s) { fields(*this, s); }
};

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
    FIXTURE(ComponentStatus),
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
