#include "trajectory_service_conversions.hpp"

#include <cmath>
#include <limits>

#include "mavstack/common/eigen_arrays.hpp"

namespace mavstack::trajectory {
namespace {
Objective objective_of(msg::OptimizedDerivative o) {
  switch (o) {
    case msg::OPTIMIZE_VELOCITY: return Objective::kVelocity;
    case msg::OPTIMIZE_ACCELERATION: return Objective::kAcceleration;
    case msg::OPTIMIZE_SNAP: return Objective::kSnap;
    default: return Objective::kJerk;
  }
}
double limit_of(double v) { return v == 0.0 ? std::numeric_limits<double>::infinity() : v; }
}  // namespace

std::variant<TrajectoryRequest, Rejection> to_core(const msg::TrajectoryRequest& message,
                                                   const std::optional<CurrentReference>& current) {
  TrajectoryRequest r;
  if (message.start_from_current()) {
    if (!current) return Rejection{"start_from_current", "no vehicle state received yet"};
    WaypointRequest w;
    w.position_W = current->p_W;
    w.yaw = current->yaw;
    r.waypoints.push_back(w);
  }
  for (const msg::Waypoint& m : message.waypoints()) {
    WaypointRequest w;
    w.position_W = to_eigen(m.p_W());
    w.yaw = m.yaw();
    const std::array<const std::array<double, 3>*, 4> values{&m.v_W(), &m.a_W(), &m.j_W(), &m.s_W()};
    for (int n = 0; n < 4; ++n) {
      if ((m.fixed_derivatives() & (2u << n)) != 0u) w.derivatives_W[static_cast<std::size_t>(n)] = to_eigen(*values[static_cast<std::size_t>(n)]);
    }
    r.waypoints.push_back(w);
  }
  r.optimize = objective_of(message.optimize());
  r.degree = message.degree() == 0 ? 10 : message.degree();
  r.limits.max = {limit_of(message.v_max()), limit_of(message.a_max()), limit_of(message.j_max()),
                  limit_of(message.s_max())};
  r.segment_times_s.assign(message.segment_times().begin(), message.segment_times().end());
  return r;
}

msg::TrajectoryRequest to_msg(const TrajectoryRequest& request, std::uint64_t request_id, bool start_from_current,
                              std::uint64_t stamp_ns) {
  msg::TrajectoryRequest m;
  m.header().stamp_ns(stamp_ns);
  m.header().sample_stamp_ns(stamp_ns);
  m.request_id(request_id);
  double yaw = 0.0;
  for (const WaypointRequest& w : request.waypoints) {
    msg::Waypoint mw;
    mw.p_W(to_array<3>(w.position_W));
    if (w.yaw) yaw = *w.yaw;  // a waypoint without yaw holds the previous one
    mw.yaw(yaw);
    std::array<std::array<double, 3>*, 4> values{&mw.v_W(), &mw.a_W(), &mw.j_W(), &mw.s_W()};
    std::uint32_t fixed = 0;
    for (int n = 0; n < 4; ++n) {
      if (const auto& d = w.derivatives_W[static_cast<std::size_t>(n)]) {
        *values[static_cast<std::size_t>(n)] = to_array<3>(*d);
        fixed |= 2u << n;
      }
    }
    mw.fixed_derivatives(fixed);
    m.waypoints().push_back(mw);
  }
  switch (request.optimize) {
    case Objective::kVelocity: m.optimize(msg::OPTIMIZE_VELOCITY); break;
    case Objective::kAcceleration: m.optimize(msg::OPTIMIZE_ACCELERATION); break;
    case Objective::kSnap: m.optimize(msg::OPTIMIZE_SNAP); break;
    default: m.optimize(msg::OPTIMIZE_JERK); break;
  }
  m.degree(static_cast<std::uint16_t>(request.degree));
  const auto limit = [](double v) { return std::isfinite(v) ? v : 0.0; };
  m.v_max(limit(request.limits.max[0]));
  m.a_max(limit(request.limits.max[1]));
  m.j_max(limit(request.limits.max[2]));
  m.s_max(limit(request.limits.max[3]));
  for (double t : request.segment_times_s) m.segment_times().push_back(t);
  m.start_from_current(start_from_current);
  return m;
}

msg::TrajectoryReply make_reply(const msg::TrajectoryRequest& request, bool accepted, const std::string& reason,
                                std::uint64_t trajectory_id, double total_duration_s, std::uint64_t stamp_ns) {
  msg::TrajectoryReply reply;
  reply.header().stamp_ns(stamp_ns);
  reply.header().sample_stamp_ns(request.header().stamp_ns());
  reply.request_id(request.request_id());
  reply.accepted(accepted);
  reply.reason(reason.substr(0, 255));
  reply.trajectory_id(accepted ? trajectory_id : 0);
  reply.total_duration_s(accepted ? total_duration_s : 0.0);
  return reply;
}
bool ServiceClock::on_state(std::uint64_t stamp_ns, std::uint64_t seq, bool finite) {
  return accepted(gate_.check(stamp_ns, seq, finite));
}

std::uint64_t ServiceClock::now(std::uint64_t request_stamp_ns) {
  if (!gate_.has_timeline()) return request_stamp_ns;
  const std::uint64_t state_ns = gate_.last_stamp_ns();
  if (request_stamp_ns <= state_ns) return state_ns;
  if (request_stamp_ns - state_ns > max_lead_ns_) {
    ++requests_future_;
    return state_ns;
  }
  return request_stamp_ns;
}
}  // namespace mavstack::trajectory
