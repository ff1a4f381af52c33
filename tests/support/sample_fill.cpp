#include "sample_fill.hpp"

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <string>

#include "sample_fields.hpp"

namespace mavstack::test {
struct AnySample::Support {
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> type;
};

AnySample::AnySample(const msg::TypeEntry& type)
    : type_(type), support_(new Support{std::unique_ptr<eprosima::fastdds::dds::TopicDataType>(type.create_type_support())}),
      data_(support_->type->createData()) {}

AnySample::~AnySample() { support_->type->deleteData(data_); }

namespace {
template <class T>
bool fill_as(const msg::TypeEntry& type, const char* name, void* sample, std::uint64_t seed) {
  if (std::string(type.name) != std::string("mavstack::msg::") + name) return false;
  Filler filler{seed, {}};
  fields(filler, *static_cast<T*>(sample));
  return true;
}
}  // namespace

void fill_sample(const msg::TypeEntry& type, void* sample, std::uint64_t seed) {
#define MAVSTACK_FILL(T) fill_as<T>(type, #T, sample, seed) ||
  const bool known = MAVSTACK_FILL(ImuSample) MAVSTACK_FILL(PoseMeasurement) MAVSTACK_FILL(RotorSpeeds)
      MAVSTACK_FILL(GroundTruth) MAVSTACK_FILL(VehicleState) MAVSTACK_FILL(RateThrustCommand)
      MAVSTACK_FILL(AngularAccelThrust) MAVSTACK_FILL(RotorCommand) MAVSTACK_FILL(RotorFailureSet)
      MAVSTACK_FILL(Trajectory) MAVSTACK_FILL(TrajectoryRequest) MAVSTACK_FILL(TrajectoryReply)
      MAVSTACK_FILL(ComponentStatus) MAVSTACK_FILL(ResetRequest) MAVSTACK_FILL(ControllerReference) MAVSTACK_FILL(FlightPhase) false;
#undef MAVSTACK_FILL
  if (!known) die(std::string("no field list for ") + type.name + ": add one to sample_fields.hpp");
}

std::vector<std::uint8_t> cdr_bytes(const msg::TypeEntry& type, const void* sample) {
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> ts(type.create_type_support());
  void* s = const_cast<void*>(sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(ts->getSerializedSizeProvider(s)());
  if (!ts->serialize(s, &payload)) die(std::string("serialize failed for ") + type.name);
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}
}  // namespace mavstack::test
