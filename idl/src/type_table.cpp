#include "mavstack/msg/type_table.hpp"

#include <cstring>
#include <memory>
#include <sstream>

#include "mavstack/msg/controlPubSubTypes.h"
#include "mavstack/msg/embedded.hpp"
#include "mavstack/msg/sensorsPubSubTypes.h"
#include "mavstack/msg/statePubSubTypes.h"
#include "mavstack/msg/statusPubSubTypes.h"
#include "mavstack/msg/trajectoryPubSubTypes.h"

namespace mavstack::msg {
namespace {
template <class T, class PubSub>
TypeEntry make_entry(const char* name, const char* family) {
  return TypeEntry{
      name, family, []() -> eprosima::fastdds::dds::TopicDataType* { return new PubSub(); },
      [](const void* s) -> const StampHeader& { return static_cast<const T*>(s)->header(); },
      [](void* s) -> StampHeader& { return static_cast<T*>(s)->header(); },
      []() -> void* { return new T(); }, [](void* s) { delete static_cast<T*>(s); },
      [](const void* s) -> void* { return new T(*static_cast<const T*>(s)); }};
}
}  // namespace

#define MAVSTACK_TYPES(X)                           \
  X(ImuSample, sensors)                             \
  X(PoseMeasurement, sensors)                       \
  X(RotorSpeeds, sensors)                           \
  X(GroundTruth, sensors)                           \
  X(VehicleState, state)                            \
  X(RateThrustCommand, control)                     \
  X(AngularAccelThrust, control)                    \
  X(RotorCommand, control)                          \
  X(ControllerReference, control)                   \
  X(RotorFailureSet, control)                       \
  X(Trajectory, trajectory)                         \
  X(TrajectoryRequest, trajectory)                  \
  X(TrajectoryReply, trajectory)                    \
  X(ComponentStatus, status)                        \
  X(FlightPhase, status)                            \
  X(ResetRequest, status)

const std::vector<TypeEntry>& type_table() {
#define MAVSTACK_ENTRY(T, F) make_entry<T, T##PubSubType>("mavstack::msg::" #T, #F),
  static const std::vector<TypeEntry> table{MAVSTACK_TYPES(MAVSTACK_ENTRY)};
#undef MAVSTACK_ENTRY
  return table;
}

const TypeEntry* find_type(std::string_view name) {
  for (const TypeEntry& e : type_table()) {
    if (name == e.name) return &e;
  }
  return nullptr;
}

#define MAVSTACK_SPECIALIZE(T, F)                                      \
  template <>                                                          \
  const TypeEntry& type_entry<T>() {                                   \
    static const TypeEntry& e = *find_type("mavstack::msg::" #T);      \
    return e;                                                          \
  }
MAVSTACK_TYPES(MAVSTACK_SPECIALIZE)
#undef MAVSTACK_SPECIALIZE

namespace {
const char* family_text(std::string_view family) {
  if (family == "header") return embedded::k_header_idl;
  if (family == "sensors") return embedded::k_sensors_idl;
  if (family == "state") return embedded::k_state_idl;
  if (family == "control") return embedded::k_control_idl;
  if (family == "trajectory") return embedded::k_trajectory_idl;
  if (family == "status") return embedded::k_status_idl;
  return nullptr;
}

void append_without_preprocessor(const char* text, std::string* out) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] == '#') continue;
    *out += line;
    *out += '\n';
  }
}
}  // namespace

namespace {
// Fast CDR's generated code does not check a bounded sequence's IDL bound when decoding: it only checks that
// the claimed length fits the bytes left (one byte per element) and then allocates that many elements. The
// bounds of trajectory.idl and status.idl, checked here.
constexpr std::size_t kMaxTrajectorySegments = 256;        // Trajectory.segments
constexpr std::size_t kMaxWaypoints = 256;                 // TrajectoryRequest.waypoints
constexpr std::size_t kMaxSegmentTimes = 255;              // TrajectoryRequest.segment_times
constexpr std::size_t kMaxStatusCounters = 32;             // ComponentStatus.counters

// Trajectory's segments are its last field, after fixed-size ones: their length sits where an empty
// Trajectory's CDR ends, and is read before decoding, as a 424-byte segment per claimed element would
// make a 190 KB sample claiming 190,000 segments cost 80 MB.
bool trajectory_length_within_bound(const std::uint8_t* data, std::size_t size) {
  static const Trajectory empty;
  static const std::size_t offset = serialize_cdr(type_entry<Trajectory>(), &empty).size() - 4;
  if (size < offset + 4) return true;  // too short to decode: Fast CDR says so
  std::uint32_t n;
  std::memcpy(&n, data + offset, 4);
  if (data[1] == 0x00) n = __builtin_bswap32(n);  // CDR_BE encapsulation
  return n <= kMaxTrajectorySegments;
}

bool within_idl_bounds(const TypeEntry& type, const void* sample) {
  if (&type == &type_entry<Trajectory>()) {
    return static_cast<const Trajectory*>(sample)->segments().size() <= kMaxTrajectorySegments;
  }
  if (&type == &type_entry<TrajectoryRequest>()) {
    const auto* r = static_cast<const TrajectoryRequest*>(sample);
    return r->waypoints().size() <= kMaxWaypoints && r->segment_times().size() <= kMaxSegmentTimes;
  }
  if (&type == &type_entry<ComponentStatus>()) {
    return static_cast<const ComponentStatus*>(sample)->counters().size() <= kMaxStatusCounters;
  }
  return true;
}
}  // namespace

bool deserialize_cdr(const TypeEntry& type, const std::uint8_t* data, std::size_t size, void* sample) {
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> support(type.create_type_support());
  // No sample within the IDL's bounds is longer than the type's maximum (what Fast DDS itself accepts).
  if (size > support->m_typeSize) return false;
  // Shorter than the encapsulation header: nothing to decode (and an empty payload has no buffer to copy into).
  if (size < 4) return false;
  if (&type == &type_entry<Trajectory>() && !trajectory_length_within_bound(data, size)) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  try {
    return support->deserialize(&payload, sample) && within_idl_bounds(type, sample);
  } catch (...) {  // fastcdr throws on truncated input
    return false;
  }
}

std::vector<std::uint8_t> serialize_cdr(const TypeEntry& type, const void* sample) {
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> support(type.create_type_support());
  void* s = const_cast<void*>(sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support->getSerializedSizeProvider(s)());
  if (!support->serialize(s, &payload)) return {};
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

std::string self_contained_idl(std::string_view family) {
  const char* text = family_text(family);
  if (text == nullptr) return {};
  std::string out;
  if (family != "header") append_without_preprocessor(embedded::k_header_idl, &out);
  append_without_preprocessor(text, &out);
  return out;
}
}  // namespace mavstack::msg
