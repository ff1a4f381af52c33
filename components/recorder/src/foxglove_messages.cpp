#include "mavstack/recorder/foxglove_messages.hpp"

#include <cstring>
#include <sstream>
#include <stdexcept>

#include "foxglove_idl_table.hpp"

namespace mavstack::recorder::foxglove {
namespace {
// XCDR1 (plain CDR) little endian: each primitive aligned to its size, counted from the end of the
// encapsulation header; strings as uint32 length (with the NUL), bytes, NUL; sequences as uint32 count,
// then the elements; enums as uint32. Foxglove's structs are not @mutable: no member headers.
class CdrWriter {
 public:
  CdrWriter() { out_ = {0x00, 0x01, 0x00, 0x00}; }  // CDR_LE, options 0
  template <class T>
  void put(T v) {
    align(sizeof(T));
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // x86-64 and aarch64 are little endian, as CDR_LE wants
    out_.insert(out_.end(), b, b + sizeof(T));
  }
  void put_bool(bool v) { out_.push_back(v ? 1 : 0); }
  void put_string(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    out_.insert(out_.end(), s.begin(), s.end());
    out_.push_back(0);
  }
  void put_count(std::size_t n) { put<std::uint32_t>(static_cast<std::uint32_t>(n)); }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  void align(std::size_t n) {
    while ((out_.size() - 4) % n != 0) out_.push_back(0);
  }
  std::vector<std::uint8_t> out_;
};

void put(CdrWriter& w, const Time& t) {
  w.put(t.sec);
  w.put(t.nsec);
}
void put(CdrWriter& w, const Duration& d) {
  w.put(d.sec);
  w.put(d.nsec);
}
void put(CdrWriter& w, const Vector3& v) {
  w.put(v.x);
  w.put(v.y);
  w.put(v.z);
}
void put(CdrWriter& w, const Point3& v) {
  w.put(v.x);
  w.put(v.y);
  w.put(v.z);
}
void put(CdrWriter& w, const Quaternion& q) {
  w.put(q.x);
  w.put(q.y);
  w.put(q.z);
  w.put(q.w);
}
void put(CdrWriter& w, const Pose& p) {
  put(w, p.position);
  put(w, p.orientation);
}
void put(CdrWriter& w, const Color& c) {
  w.put(c.r);
  w.put(c.g);
  w.put(c.b);
  w.put(c.a);
}
void put(CdrWriter& w, const KeyValuePair& kv) {
  w.put_string(kv.key);
  w.put_string(kv.value);
}
void put(CdrWriter& w, const ArrowPrimitive& a) {
  put(w, a.pose);
  w.put(a.shaft_length);
  w.put(a.shaft_diameter);
  w.put(a.head_length);
  w.put(a.head_diameter);
  put(w, a.color);
}
void put(CdrWriter& w, const CubePrimitive& c) {
  put(w, c.pose);
  put(w, c.size);
  put(w, c.color);
}
void put(CdrWriter& w, const SpherePrimitive& s) {
  put(w, s.pose);
  put(w, s.size);
  put(w, s.color);
}
void put(CdrWriter& w, const CylinderPrimitive& c) {
  put(w, c.pose);
  put(w, c.size);
  w.put(c.bottom_scale);
  w.put(c.top_scale);
  put(w, c.color);
}
void put(CdrWriter& w, const std::uint32_t& v) { w.put(v); }
template <class T>
void put_sequence(CdrWriter& w, const std::vector<T>& v) {
  w.put_count(v.size());
  for (const T& e : v) put(w, e);
}
void put(CdrWriter& w, const LinePrimitive& l) {
  w.put(static_cast<std::uint32_t>(l.type));
  put(w, l.pose);
  w.put(l.thickness);
  w.put_bool(l.scale_invariant);
  put_sequence(w, l.points);
  put(w, l.color);
  put_sequence(w, l.colors);
  put_sequence(w, l.indices);
}
void put(CdrWriter& w, const TextPrimitive& t) {
  put(w, t.pose);
  w.put_bool(t.billboard);
  w.put(t.font_size);
  w.put_bool(t.scale_invariant);
  put(w, t.color);
  w.put_string(t.text);
}
void put(CdrWriter& w, const SceneEntity& e) {
  put(w, e.timestamp);
  w.put_string(e.frame_id);
  w.put_string(e.id);
  put(w, e.lifetime);
  w.put_bool(e.frame_locked);
  put_sequence(w, e.metadata);
  put_sequence(w, e.arrows);
  put_sequence(w, e.cubes);
  put_sequence(w, e.spheres);
  put_sequence(w, e.cylinders);
  put_sequence(w, e.lines);
  w.put_count(0);  // triangles
  put_sequence(w, e.texts);
  w.put_count(0);  // models
}
void put(CdrWriter& w, const SceneEntityDeletion& d) {
  put(w, d.timestamp);
  w.put(static_cast<std::uint32_t>(d.type));
  w.put_string(d.id);
}

const char* idl_file(std::string_view type) {
  for (const detail::IdlFile* f = detail::kIdlFiles; f->name; ++f) {
    if (type == f->name) return f->text;
  }
  return nullptr;
}

// Depth first over #include "foxglove/X.idl": dependencies before their users, each file once.
void append_with_includes(std::string_view type, std::vector<std::string>* done, std::string* out) {
  for (const auto& d : *done) {
    if (d == type) return;
  }
  const char* text = idl_file(type);
  if (!text) throw std::invalid_argument("no Foxglove schema '" + std::string(type) + "' in idl/foxglove/");
  done->emplace_back(type);
  std::istringstream lines(text);
  std::string body;
  for (std::string line; std::getline(lines, line);) {
    constexpr std::string_view kInclude = "#include \"foxglove/";
    if (line.rfind(kInclude, 0) == 0) {
      const auto end = line.find(".idl\"", kInclude.size());
      if (end == std::string::npos) throw std::invalid_argument("idl/foxglove/" + std::string(type) + ".idl: bad #include");
      append_with_includes(std::string_view(line).substr(kInclude.size(), end - kInclude.size()), done, out);
    } else if (line.empty() || line[0] != '#') {
      body += line;
      body += '\n';
    }
  }
  *out += body;
}
}  // namespace

Time to_time(std::uint64_t stamp_ns) {
  return {static_cast<std::uint32_t>(stamp_ns / 1'000'000'000ull), static_cast<std::uint32_t>(stamp_ns % 1'000'000'000ull)};
}

std::vector<std::uint8_t> serialize(const FrameTransform& m) {
  CdrWriter w;
  put(w, m.timestamp);
  w.put_string(m.parent_frame_id);
  w.put_string(m.child_frame_id);
  put(w, m.translation);
  put(w, m.rotation);
  return w.take();
}

std::vector<std::uint8_t> serialize(const PosesInFrame& m) {
  CdrWriter w;
  put(w, m.timestamp);
  w.put_string(m.frame_id);
  put_sequence(w, m.poses);
  return w.take();
}

std::vector<std::uint8_t> serialize(const SceneUpdate& m) {
  CdrWriter w;
  put_sequence(w, m.deletions);
  put_sequence(w, m.entities);
  return w.take();
}

std::vector<std::uint8_t> serialize(const ErrorVector& m) {
  CdrWriter w;
  w.put(m.stamp_ns);
  for (double v : m.error_W) w.put(v);
  w.put(m.norm_m);
  for (double v : m.bound_W) w.put(v);
  return w.take();
}

std::string schema_name(std::string_view type) {
  return type == "ErrorVector" ? "mavstack::scene::ErrorVector" : "foxglove::" + std::string(type);
}

std::string schema_text(std::string_view type) {
  std::vector<std::string> done;
  std::string out;
  append_with_includes(type, &done, &out);
  return out;
}
}  // namespace mavstack::recorder::foxglove
