#pragma once
// msg::Trajectory <-> PiecewisePolynomial. Shared by the trajectory service (writes) and the position
// controller (reads and samples it at each state's stamp). DDS-free: only the generated message types.
#include <cstdint>
#include <string>

#include "mavstack/msg/trajectory.h"
#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::trajectory {
constexpr int kMaxMessageCoefficients = 13;  // coeff_* arrays in trajectory.idl: degree <= 12
constexpr std::size_t kMaxMessageSegments = 256;
// A trajectory may start up to this long after the vehicle's latest time (`mav fly` requests each phase
// for its start, seconds ahead); one starting later is from the far future and would never begin.
constexpr std::uint64_t kMaxStartLeadNs = 60'000'000'000ull;

struct StampedTrajectory {
  PiecewisePolynomial polynomial;
  std::uint64_t start_time_ns{0};  // absolute time of segment 0's t = 0
  std::uint64_t trajectory_id{0};
  std::uint64_t request_id{0};
};

/// @throws std::invalid_argument if the message is malformed (no segments, degree over 12, a duration
/// that is not finite and positive, a non-finite coefficient); the message is then not used.
StampedTrajectory to_core(const msg::Trajectory& message);

/// @throws std::invalid_argument if the trajectory does not fit the message (degree > 12, > 256 segments).
msg::Trajectory to_msg(const StampedTrajectory& trajectory, std::uint64_t stamp_ns);
}  // namespace mavstack::trajectory
