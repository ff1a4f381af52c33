#include "mavstack/sysid/sysid_config.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "mavstack/config/config_node.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::sysid {
namespace {
constexpr double kPi = 3.14159265358979323846;
const char* const kNames[4] = {"k_wx", "k_wy", "k_wz", "k_T"};

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}
}  // namespace

SysidOptions load_sysid_options(const config::ConfigNode& node) {
  SysidOptions o;
  node.reject_unknown_keys({"rest_duration_s", "gyro_noise_sigma", "accel_noise_sigma", "estimate_accel_bias",
                            "min_rotor_speed_rad_s", "unmodeled_accel_density", "initial_k_w", "initial_k_w_sigma",
                            "max_gap_s", "trace_period_s", "convergence_tolerance"});
  node.read_optional("rest_duration_s", &o.rest_duration_s);
  node.read_optional("gyro_noise_sigma", &o.gyro_noise_sigma);
  node.read_optional("accel_noise_sigma", &o.accel_noise_sigma);
  node.read_optional("estimate_accel_bias", &o.estimate_accel_bias);
  node.read_optional("min_rotor_speed_rad_s", &o.min_rotor_speed_rad_s);
  node.read_optional("unmodeled_accel_density", &o.unmodeled_accel_density);
  node.read_optional("initial_k_w", &o.initial_k_w);
  node.read_optional("initial_k_w_sigma", &o.initial_k_w_sigma);
  node.read_optional("max_gap_s", &o.max_gap_s);
  node.read_optional("trace_period_s", &o.trace_period_s);
  node.read_optional("convergence_tolerance", &o.convergence_tolerance);
  node.check(o.rest_duration_s >= 0.0, "rest_duration_s", "must be >= 0");
  node.check(o.gyro_noise_sigma > 0.0, "gyro_noise_sigma", "must be > 0");
  node.check(o.accel_noise_sigma > 0.0, "accel_noise_sigma", "must be > 0");
  node.check(o.min_rotor_speed_rad_s >= 0.0, "min_rotor_speed_rad_s", "must be >= 0");
  node.check(o.unmodeled_accel_density >= 0.0, "unmodeled_accel_density", "must be >= 0");
  node.check((o.initial_k_w_sigma.array() > 0.0).all(), "initial_k_w_sigma", "each must be > 0");
  node.check(o.max_gap_s > 0.0, "max_gap_s", "must be > 0");
  node.check(o.trace_period_s > 0.0, "trace_period_s", "must be > 0");
  node.check(o.convergence_tolerance > 0.0 && o.convergence_tolerance < 1.0, "convergence_tolerance",
             "must be in (0, 1)");
  return o;
}

std::string format_result(const SysidResult& r) {
  std::ostringstream out;
  for (int i = 0; i < 4; ++i) {
    const Estimate& e = r.k[static_cast<std::size_t>(i)];
    char line[160];
    if (!e.valid) {
      std::snprintf(line, sizeof line, "%-4s = (no estimate yet)\n", kNames[i]);
    } else if (std::isnan(e.convergence_time_s)) {
      std::snprintf(line, sizeof line, "%-4s = %.5e +- %.2e (%.3f %%), not converged\n", kNames[i], e.value, e.sigma,
                    100.0 * e.sigma / std::abs(e.value));
    } else {
      std::snprintf(line, sizeof line, "%-4s = %.5e +- %.2e (%.3f %%), converged after %.2f s\n", kNames[i], e.value,
                    e.sigma, 100.0 * e.sigma / std::abs(e.value), e.convergence_time_s);
    }
    out << line;
  }
  char line[200];
  std::snprintf(line, sizeof line,
                "gyro bias [%.2e %.2e %.2e] rad/s, accel z bias %.4f +- %.4f m/s^2, %llu samples over %.1f s "
                "(%llu skipped)\n",
                r.gyro_bias_B.x(), r.gyro_bias_B.y(), r.gyro_bias_B.z(), r.accel_bias_z, r.accel_bias_z_sigma,
                static_cast<unsigned long long>(r.samples_used), r.estimation_duration_s,
                static_cast<unsigned long long>(r.samples_skipped));
  out << line;
  return out.str();
}

std::string lumped_vehicle_yaml(const vehicle::VehicleDescription& base, const SysidResult& r,
                                const std::string& comment) {
  std::ostringstream y;
  y << "# " << comment << "\n"
    << "# Identified in flight (Sec. III-D, mavstack sysid): lumped k of Eq. 18 with its std; rotor limits,\n"
    << "# timing and allocation copied from the vehicle the estimation ran with. Read by\n"
    << "# mavstack::vehicle::load_vehicle_file (keys as in deploy/vehicles/firefly_lumped.yaml).\n"
    << "name: " << base.name << "_identified\n"
    << "arm_length: " << number(base.arm_length_m) << "            # l (m)\n"
    << "gravity: " << number(base.gravity_m_s2) << "               # (m/s^2)\n"
    << "lumped:                          # u_i = diag(k) A n^2, n in rad/s (Eq. 18)\n";
  for (int i = 0; i < 4; ++i) {
    const Estimate& e = r.k[static_cast<std::size_t>(i)];
    std::string line = "  " + std::string(kNames[i]) + ": " + number(e.value);
    line.resize(std::max<std::size_t>(line.size() + 1, 33), ' ');
    y << line << "# +- " << number(e.sigma) << " (1 sigma)"
      << (std::isnan(e.convergence_time_s) ? std::string(", not converged")
                                           : ", converged after " + number(e.convergence_time_s) + " s")
      << "\n";
  }
  y << "rotor:\n"
    << "  speed_min: " << number(base.rotor_speed_min_rad_s) << "                 # (rad/s)\n"
    << "  speed_max: " << number(base.rotor_speed_max_rad_s) << "                 # (rad/s)\n"
    << "  time_constant_up: " << number(base.motor_time_constant_up_s) << "       # (s)\n"
    << "  time_constant_down: " << number(base.motor_time_constant_down_s) << "     # (s)\n"
    << "  speed_unit_rpm: " << number(base.rotor_speed_unit_rad_s * 60.0 / (2.0 * kPi))
    << "           # c_rpm of Eq. 19\n"
    << "allocation:\n"
    << "  geometry: " << base.geometry << "\n";
  if (!base.geometry_library.empty()) y << "  library: \"" << base.geometry_library << "\"\n";
  if (!base.failed_rotors.empty()) {
    y << "  failed_rotors: [";
    for (std::size_t i = 0; i < base.failed_rotors.size(); ++i) y << (i ? ", " : "") << base.failed_rotors[i];
    y << "]\n";
  }
  if (!base.rotors.empty()) {
    y << "  rotors:\n";
    for (const vehicle::RotorDescription& rotor : base.rotors) {
      y << "    - {position: [" << number(rotor.position_B.x()) << ", " << number(rotor.position_B.y()) << ", "
        << number(rotor.position_B.z()) << "], spin: " << rotor.spin << "}\n";
    }
  }
  return y.str();
}

}  // namespace mavstack::sysid
