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

bool deserialize_cdr(const TypeEntry& type, const std::uint8_t* data, std::size_t size, void* sample) {
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> support(type.create_type_support());
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  try {
    return support->deserialize(&payload, sample);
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
