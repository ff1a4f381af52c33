#include "recording_identification.hpp"

#include "mavstack/common/eigen_arrays.hpp"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/type_table.hpp"
#include "mavstack/recorder/mcap_reader.hpp"
#include "sysid_conversions.hpp"

namespace mavstack::sysid {
std::optional<TimeWindow> find_flight_phase(const std::string& file, const std::string& phase) {
  std::optional<TimeWindow> window;
  msg::FlightPhase message;
  recorder::read_mcap(file, [&](const recorder::McapMessage& m) {
    if (m.topic == "mavstack/flight_phase" &&
        msg::deserialize_cdr(msg::type_entry<msg::FlightPhase>(), m.data.data(), m.data.size(), &message) &&
        message.name().to_string() == phase) {
      window = TimeWindow{message.start_ns(), message.end_ns()};
    }
  });
  return window;
}

RecordingIdentification identify_recording(const std::string& file, const allocation::AllocationSetup& setup,
                                           const TimeWindow& window, const SysidOptions& options) {
  RecordingIdentification r{0, 0, 0, 0, OfflineIdentification(setup, options), {}};
  msg::ImuSample imu;
  msg::RotorSpeeds speeds;
  const recorder::McapReadResult read = recorder::read_mcap(file, [&](const recorder::McapMessage& m) {
    if (m.topic == "mavstack/imu") {
      if (!msg::deserialize_cdr(msg::type_entry<msg::ImuSample>(), m.data.data(), m.data.size(), &imu)) {
        ++r.undecodable;
        return;
      }
      if (!window.contains(imu.header().stamp_ns())) return;
      ++r.imu;
      r.identification.add_imu(imu.header().stamp_ns(), to_eigen(imu.gyro_B()), to_eigen(imu.accel_B()));
    } else if (m.topic == "mavstack/rotor_speeds") {
      if (!msg::deserialize_cdr(msg::type_entry<msg::RotorSpeeds>(), m.data.data(), m.data.size(), &speeds)) {
        ++r.undecodable;
        return;
      }
      if (!window.contains(speeds.header().stamp_ns())) return;
      ++r.rotor_speeds;
      if (const std::optional<RotorVector> n = to_core(speeds)) r.identification.add_rotor_speeds(speeds.header().stamp_ns(), *n);
    }
  });
  r.messages = read.messages;
  r.damage_warning = recorder::damage_warning(file, read);
  return r;
}
}  // namespace mavstack::sysid
