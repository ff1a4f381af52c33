#pragma once
// Foxglove's own message schemas (idl/foxglove/, from foxglove/schemas schemas/omgidl/foxglove/) as plain
// C++ structs, and their CDR as MCAP "cdr" channels carry it: XCDR1 little endian with the 4-byte
// encapsulation header 00 01 00 00, like every other channel of a mavstack recording. Pure C++, no DDS.
//
// Schema names are the OMG IDL scoped names, "foxglove::FrameTransform": Foxglove's panels match
// "foxglove::<Type>" for omgidl schemas (addFoxgloveSchema adds that IDL variant next to
// "foxglove.<Type>", which is the protobuf/JSON name), and @foxglove/omgidl-serialization looks the root
// type up by that same scoped name in the parsed schema.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mavstack::recorder::foxglove {

struct Time {
  std::uint32_t sec{0};
  std::uint32_t nsec{0};
};
/// Nanoseconds (simulated clock of the stamps) as a Foxglove Time.
Time to_time(std::uint64_t stamp_ns);

struct Duration {
  std::int32_t sec{0};
  std::uint32_t nsec{0};
};
struct Vector3 {
  double x{0.0}, y{0.0}, z{0.0};
};
struct Point3 {
  double x{0.0}, y{0.0}, z{0.0};
};
struct Quaternion {  // x, y, z, w order, as Foxglove's schema has it
  double x{0.0}, y{0.0}, z{0.0}, w{1.0};
};
struct Pose {
  Vector3 position;
  Quaternion orientation;
};
struct Color {  // RGBA in [0, 1]
  double r{1.0}, g{1.0}, b{1.0}, a{1.0};
};
struct KeyValuePair {
  std::string key, value;
};

struct FrameTransform {
  Time timestamp;
  std::string parent_frame_id;
  std::string child_frame_id;
  Vector3 translation;  // of the child's origin, in the parent frame
  Quaternion rotation;  // maps child coordinates to parent coordinates
};

struct PosesInFrame {
  Time timestamp;
  std::string frame_id;
  std::vector<Pose> poses;
};

struct ArrowPrimitive {
  Pose pose;  // tail; identity points along +x
  double shaft_length{0.0}, shaft_diameter{0.0}, head_length{0.0}, head_diameter{0.0};
  Color color;
};
struct CubePrimitive {
  Pose pose;
  Vector3 size;
  Color color;
};
struct SpherePrimitive {
  Pose pose;
  Vector3 size;  // diameter per axis
  Color color;
};
struct CylinderPrimitive {
  Pose pose;
  Vector3 size;
  double bottom_scale{1.0}, top_scale{1.0};
  Color color;
};
enum class LineType : std::uint32_t { kLineStrip = 0, kLineLoop = 1, kLineList = 2 };
struct LinePrimitive {
  LineType type{LineType::kLineStrip};
  Pose pose;
  double thickness{0.0};
  bool scale_invariant{false};  // thickness in pixels (true) or metres (false)
  std::vector<Point3> points;
  Color color;
  std::vector<Color> colors;
  std::vector<std::uint32_t> indices;
};
struct TextPrimitive {
  Pose pose;
  bool billboard{true};
  double font_size{0.0};
  bool scale_invariant{false};
  Color color;
  std::string text;
};
/// Triangle lists and models are part of the schema but never written here: their sequences stay empty.
struct SceneEntity {
  Time timestamp;
  std::string frame_id;
  std::string id;  // replaces the earlier entity of this id on its topic
  Duration lifetime;  // 0: until replaced
  bool frame_locked{false};
  std::vector<KeyValuePair> metadata;
  std::vector<ArrowPrimitive> arrows;
  std::vector<CubePrimitive> cubes;
  std::vector<SpherePrimitive> spheres;
  std::vector<CylinderPrimitive> cylinders;
  std::vector<LinePrimitive> lines;
  std::vector<TextPrimitive> texts;
};
enum class SceneEntityDeletionType : std::uint32_t { kMatchingId = 0, kAll = 1 };
struct SceneEntityDeletion {
  Time timestamp;
  SceneEntityDeletionType type{SceneEntityDeletionType::kMatchingId};
  std::string id;
};
struct SceneUpdate {
  std::vector<SceneEntityDeletion> deletions;
  std::vector<SceneEntity> entities;
};

/// The recorder's own derived schema (idl/scene/ErrorVector.idl, "mavstack::scene::ErrorVector").
struct ErrorVector {
  std::uint64_t stamp_ns{0};
  double error_W[3]{0.0, 0.0, 0.0};
  double norm_m{0.0};
  double bound_W[3]{0.0, 0.0, 0.0};
};

/// CDR bytes (encapsulation header included) of one message.
std::vector<std::uint8_t> serialize(const FrameTransform& message);
std::vector<std::uint8_t> serialize(const PosesInFrame& message);
std::vector<std::uint8_t> serialize(const SceneUpdate& message);
std::vector<std::uint8_t> serialize(const ErrorVector& message);

/// The schema name of a root type, e.g. "foxglove::FrameTransform" (see the file comment);
/// "mavstack::scene::ErrorVector" for the recorder's own.
std::string schema_name(std::string_view type);
/// Self-contained OMG IDL of `type` ("FrameTransform", "PosesInFrame", "SceneUpdate", ...): its
/// idl/foxglove file after the files it includes, each once, preprocessor lines removed (an MCAP
/// "omgidl" schema has no include path). @throws std::invalid_argument for a type not in idl/foxglove/.
std::string schema_text(std::string_view type);
}  // namespace mavstack::recorder::foxglove
