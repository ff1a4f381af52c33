#pragma once
// The bytes of fuzz_trajectory: a trajectory request and the service's geofence, in the encoding of
// fuzz_input.hpp. Layout: objective byte (1..4 valid, raw), degree (int8, raw), limit mask and the given
// limits, geofence flag and min/max, waypoint count, per waypoint position, a mask (bit 0 yaw, bits 1..4
// velocity..snap) and the given values, segment time count and the times.
#include <cmath>
#include <limits>
#include <string>

#include "fuzz_input.hpp"
#include "mavstack/trajectory/trajectory_request.hpp"

namespace mavstack::fuzz {
struct TrajectoryCase {
  trajectory::TrajectoryRequest request;
  trajectory::TrajectoryServiceConfig config;
};

inline Eigen::Vector3d vector3(Input& in) {
  const double x = in.number(), y = in.number(), z = in.number();
  return {x, y, z};
}

inline TrajectoryCase decode_trajectory(Input& in) {
  TrajectoryCase c;
  trajectory::TrajectoryRequest& r = c.request;
  r.optimize = static_cast<trajectory::Objective>(in.byte() % 8);
  r.degree = static_cast<std::int8_t>(in.byte());
  const std::uint8_t limits = in.byte();
  for (int n = 0; n < 4; ++n) {
    if ((limits & (1U << n)) != 0U) r.limits.max[static_cast<std::size_t>(n)] = in.number();
  }
  if ((in.byte() & 1U) != 0U) {
    c.config.geofence_min_W = vector3(in);
    c.config.geofence_max_W = vector3(in);
  }
  const int count = in.byte();
  for (int k = 0; k < count && !in.at_end(); ++k) {
    trajectory::WaypointRequest w;
    w.position_W = vector3(in);
    const std::uint8_t mask = in.byte();
    if ((mask & 1U) != 0U) w.yaw = in.number();
    for (int n = 0; n < 4; ++n) {
      if ((mask & (2U << n)) != 0U) w.derivatives_W[static_cast<std::size_t>(n)] = vector3(in);
    }
    r.waypoints.push_back(w);
  }
  const int times = in.byte();
  for (int m = 0; m < times && !in.at_end(); ++m) r.segment_times_s.push_back(in.number());
  return c;
}

/// The bytes that decode_trajectory turns into `request` (no geofence).
inline std::string encode_trajectory(const trajectory::TrajectoryRequest& r) {
  Output out;
  out.byte(static_cast<std::uint8_t>(r.optimize));
  out.byte(static_cast<std::uint8_t>(static_cast<std::int8_t>(r.degree)));
  std::uint8_t limits = 0;
  for (int n = 0; n < 4; ++n) {
    if (std::isfinite(r.limits.max[static_cast<std::size_t>(n)])) limits |= static_cast<std::uint8_t>(1U << n);
  }
  out.byte(limits);
  for (int n = 0; n < 4; ++n) {
    if ((limits & (1U << n)) != 0U) out.number(r.limits.max[static_cast<std::size_t>(n)]);
  }
  out.byte(0);
  out.byte(static_cast<std::uint8_t>(r.waypoints.size()));
  for (const trajectory::WaypointRequest& w : r.waypoints) {
    for (int i = 0; i < 3; ++i) out.number(w.position_W(i));
    std::uint8_t mask = w.yaw ? 1U : 0U;
    for (int n = 0; n < 4; ++n) {
      if (w.derivatives_W[static_cast<std::size_t>(n)]) mask |= static_cast<std::uint8_t>(2U << n);
    }
    out.byte(mask);
    if (w.yaw) out.number(*w.yaw);
    for (const auto& d : w.derivatives_W) {
      if (d) {
        for (int i = 0; i < 3; ++i) out.number((*d)(i));
      }
    }
  }
  out.byte(static_cast<std::uint8_t>(r.segment_times_s.size()));
  for (const double t : r.segment_times_s) out.number(t);
  return out.bytes();
}
}  // namespace mavstack::fuzz
