#pragma once
// The fields of every mavstack message struct, listed once in IDL order, and a Filler that gives each
// field a distinct, non-default value. Shared by the DDS round-trip test and the Foxglove fixtures: a
// field missing here makes both fail (the fixtures' JSON no longer matches what Foxglove decodes).
#include <array>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

#include "mavstack/msg/control.h"
#include "mavstack/msg/header.h"
#include "mavstack/msg/sensors.h"
#include "mavstack/msg/state.h"
#include "mavstack/msg/status.h"
#include "mavstack/msg/trajectory.h"

namespace mavstack::test {
using namespace mavstack::msg;
using std::uint16_t;
using std::uint8_t;
using std::uint32_t;
using std::uint64_t;
using std::size_t;

// ---- field lists, one per struct, in IDL order ----
#define F(x) v(#x, s.x())
template <class V> inline void fields(V& v, StampHeader& s) { F(stamp_ns); F(sample_stamp_ns); F(seq); }
template <class V> inline void fields(V& v, ImuSample& s) { F(header); F(gyro_B); F(accel_B); F(lockstep_attempt); F(lockstep_call); }
template <class V> inline void fields(V& v, PoseMeasurement& s) { F(header); F(p_W); F(q_WB); F(covariance); }
template <class V> inline void fields(V& v, RotorSpeeds& s) {
  F(header); F(rotor_count); F(speed_raw); F(speed_unit_rad_s); F(speed_rad_s);
}
template <class V> inline void fields(V& v, GroundTruth& s) {
  F(header); F(p_W); F(v_W); F(a_W); F(q_WB); F(w_B); F(wind_W); F(rotor_speed_rad_s); F(rotor_count); F(landed);
}
template <class V> inline void fields(V& v, VehicleState& s) {
  F(header); F(p_W); F(v_W); F(q_WB); F(w_B); F(a_W); F(gyro_bias_B); F(accel_bias_B); F(covariance_diag);
  F(status_flags);
}
template <class V> inline void fields(V& v, RateThrustCommand& s) { F(header); F(w_cmd_B); F(thrust_m_s2); F(status_flags); }
template <class V> inline void fields(V& v, AngularAccelThrust& s) {
  F(header); F(w_dot_cmd_B); F(thrust_m_s2); F(status_flags);
}
template <class V> inline void fields(V& v, RotorCommand& s) {
  F(header); F(rotor_count); F(speed_rad_s); F(status_flags); F(attainable_axes);
}
template <class V> inline void fields(V& v, RotorFailureSet& s) { F(header); F(rotor_count); F(failed); }
template <class V> inline void fields(V& v, TrajectorySegment& s) {
  F(duration_s); F(coeff_x); F(coeff_y); F(coeff_z); F(coeff_yaw);
}
template <class V> inline void fields(V& v, Trajectory& s) {
  F(header); F(trajectory_id); F(request_id); F(start_time_ns); F(degree); F(segments);
}
template <class V> inline void fields(V& v, Waypoint& s) {
  F(p_W); F(yaw); F(v_W); F(a_W); F(j_W); F(s_W); F(fixed_derivatives);
}
template <class V> inline void fields(V& v, TrajectoryRequest& s) {
  F(header); F(request_id); F(requester); F(waypoints); F(degree); F(optimize); F(v_max); F(a_max); F(j_max);
  F(s_max); F(segment_times); F(start_from_current);
}
template <class V> inline void fields(V& v, TrajectoryReply& s) {
  F(header); F(request_id); F(accepted); F(reason); F(trajectory_id); F(total_duration_s);
}
template <class V> inline void fields(V& v, StatusCounter& s) { F(name); F(value); }
template <class V> inline void fields(V& v, ComponentStatus& s) {
  F(header); F(component_name); F(process_name); F(pid); F(level); F(flags); F(message); F(counters);
}
template <class V> inline void fields(V& v, ControllerReference& s) {
  F(header); F(trajectory_id); F(p_ref_W); F(v_ref_W); F(a_ref_W); F(j_ref_W); F(yaw_ref); F(yaw_rate_ref); F(p_est_W); F(status_flags);
}
template <class V> inline void fields(V& v, FlightPhase& s) { F(header); F(scenario); F(index); F(name); F(start_ns); F(end_ns); F(request_id); }
template <class V> inline void fields(V& v, ResetRequest& s) { F(header); F(request_id); F(component_name); }
#undef F

[[noreturn]] inline void die(const std::string& what) {
  std::cerr << "sample_fields: " << what << "\n";
  std::exit(1);
}

// ---- filling: every value comes from a running counter k, so values are distinct within and across types ----
struct Filler {
  uint64_t k;
  std::string path;  // field path, for error messages

  template <class T> void operator()(const char* name, T& x) {
    const std::string saved = path;
    path += std::string(path.empty() ? "" : ".") + name;
    fill(x);
    path = saved;
  }

  void fill(double& d) {
    // Edge cases now and then (signed zero, extremes, subnormal), otherwise non-terminating binary fractions,
    // alternating in sign.
    static constexpr double special[] = {-0.0, 1e300, -2.2250738585072014e-308, 4.9406564584124654e-324,
                                         -1.7976931348623157e308, 0.1};
    const uint64_t i = k++;
    if (i % 11 == 5) {
      d = special[(i / 11) % std::size(special)];
    } else {
      d = (i % 2 ? -1.0 : 1.0) * (static_cast<double>(i) + 1.0 / 3.0) * 1.1;
    }
  }
  // Above 2^53 (not exact as a JS number) and, every other value, above 2^63 (negative if read as int64).
  void fill(uint64_t& x) {
    const uint64_t i = k++;
    x = (i % 2) ? 0xF000000000000000ull + i * 0x10001ull : 1700000000000000000ull + i * 1000003ull;
  }
  void fill(uint32_t& x) { x = 0x80000000u + static_cast<uint32_t>(k++) * 7u; }  // above 2^31
  void fill(uint16_t& x) { x = static_cast<uint16_t>(0x8000u + (k++ % 0x7fff)); }  // above 2^15
  void fill(uint8_t& x) { x = static_cast<uint8_t>(0x80u + (k++ % 0x7f)); }         // above 2^7
  void fill(bool& b) { b = true; ++k; }  // scalar booleans: true (false is the default)
  template <size_t N> void fill(std::array<bool, N>& a) {
    for (size_t i = 0; i < N; ++i) a[i] = (k + i) % 3 != 0;  // both values, N >= 3
    ++k;
  }
  void fill(StatusLevel& e) { e = (k++ % 2) ? STATUS_WARN : STATUS_ERROR; }
  void fill(OptimizedDerivative& e) { e = (k++ % 2) ? OPTIMIZE_JERK : OPTIMIZE_SNAP; }
  template <size_t N> void fill(eprosima::fastrtps::fixed_string<N>& s) {
    // Non-ASCII UTF-8, a quote and a backslash; short bounds are filled up to exactly the bound.
    const std::string leaf = path.substr(path.rfind('.') + 1);
    std::string want = leaf + "#" + std::to_string(k++) + " \xC2\xB5s \"q\" \\ \xC3\xBC";
    if (want.size() > N) die(path + ": test string longer than its bound");
    if (N <= 32) want.resize(N, 'x');
    s = want;
    if (std::string(s.c_str()) != want) die(path + ": bounded string did not keep the value");
  }
  template <class T, size_t N> void fill(std::array<T, N>& a) {
    for (T& e : a) fill(e);
  }
  template <class T> void fill(std::vector<T>& v) {
    v.resize(2 + (k++ % 2));  // 2 or 3 elements
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string saved = path;
      path += "[" + std::to_string(i) + "]";
      fill(v[i]);
      path = saved;
    }
  }
  template <class T> std::enable_if_t<std::is_class_v<T>> fill(T& s) { fields(*this, s); }
};

}  // namespace mavstack::test
