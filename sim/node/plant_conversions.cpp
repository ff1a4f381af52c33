#include "plant_conversions.hpp"

#include <cmath>

#include "mavstack/common/eigen_arrays.hpp"

namespace mavstack::sim {
std::vector<vehicle::RotorDescription> rotors_from_geometry(const allocation::Geometry& geometry,
                                                            const vehicle::VehicleDescription& vehicle) {
  std::vector<vehicle::RotorDescription> out;
  for (const allocation::Rotor& r : geometry.rotors()) {
    vehicle::RotorDescription d;
    d.position_B = r.position_l * vehicle.arm_length_m;
    d.spin = r.spin;
    d.moment_constant = vehicle.rotor_moment_constant * r.moment_factor;
    out.push_back(d);
  }
  return out;
}

msg::ImuSample to_msg(const ImuSample& imu) {
  msg::ImuSample m;
  m.header().stamp_ns(imu.stamp_ns);
  m.header().sample_stamp_ns(imu.stamp_ns);
  m.gyro_B(to_array<3>(imu.w_B));
  m.accel_B(to_array<3>(imu.f_B));
  return m;
}

msg::PoseMeasurement to_msg(const PoseMeasurement& pose, const PoseSensorConfig& sensor) {
  msg::PoseMeasurement m;
  m.header().stamp_ns(pose.stamp_ns);
  m.header().sample_stamp_ns(pose.stamp_ns);
  m.p_W(to_array<3>(pose.p_W));
  m.q_WB(to_array(pose.q_WB));
  const double sp = sensor.position_sigma_m * sensor.position_sigma_m;
  const double sa = std::pow(sensor.attitude_sigma_deg * M_PI / 180.0, 2);
  for (int i = 0; i < 6; ++i) m.covariance()[static_cast<std::size_t>(i * 7)] = i < 3 ? sp : sa;
  return m;
}

msg::RotorSpeeds to_msg(const RotorSpeedMeasurement& speeds, double speed_unit_rad_s) {
  msg::RotorSpeeds m;
  m.header().stamp_ns(speeds.stamp_ns);
  m.header().sample_stamp_ns(speeds.stamp_ns);
  m.rotor_count(static_cast<std::uint16_t>(speeds.rotor_count));
  m.speed_unit_rad_s(speed_unit_rad_s);
  for (int i = 0; i < speeds.rotor_count; ++i) {
    m.speed_raw()[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(speeds.units[i]);
    m.speed_rad_s()[static_cast<std::size_t>(i)] = speeds.speed_rad_s[i];
  }
  return m;
}

msg::GroundTruth to_msg(const GroundTruth& truth, int rotor_count) {
  msg::GroundTruth m;
  m.header().stamp_ns(truth.stamp_ns);
  m.header().sample_stamp_ns(truth.stamp_ns);
  m.p_W(to_array<3>(truth.p_W));
  m.v_W(to_array<3>(truth.v_W));
  m.a_W(to_array<3>(truth.a_W));
  m.q_WB(to_array(truth.q_WB));
  m.w_B(to_array<3>(truth.w_B));
  m.wind_W(to_array<3>(truth.wind_W));
  m.rotor_count(static_cast<std::uint16_t>(rotor_count));
  for (int i = 0; i < rotor_count; ++i) m.rotor_speed_rad_s()[static_cast<std::size_t>(i)] = truth.rotor_speed_rad_s[i];
  m.landed(truth.landed);
  return m;
}

std::optional<RotorCommand> to_core(const msg::RotorCommand& command, int rotor_count) {
  if (command.rotor_count() != rotor_count) return std::nullopt;
  RotorCommand c;
  c.armed = true;
  c.speed_rad_s.resize(rotor_count);
  for (int i = 0; i < rotor_count; ++i) c.speed_rad_s[i] = command.speed_rad_s()[static_cast<std::size_t>(i)];
  return c;
}
}  // namespace mavstack::sim
