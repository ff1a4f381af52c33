#include "mavstack/sim/sim_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "mavstack/config/config_node.hpp"
#include "mavstack/sim/plant_model.hpp"

namespace mavstack::sim {
namespace {

using config::ConfigNode;

constexpr double kNsPerS = 1e9;
constexpr double kMaxSubstepS = 1e-3;  // the plant is integrated at 1 kHz or faster
constexpr int kMaxSubsteps = 1000;

bool all_nonnegative(const Eigen::Vector3d& v) { return v.allFinite() && (v.array() >= 0.0).all(); }

// A duration (s) as a whole number of ns, or -1 if it is not one (to within decimal rounding).
long long exact_ns(double seconds) {
  const double ns = seconds * kNsPerS;
  const double rounded = std::round(ns);
  return std::abs(ns - rounded) <= 1e-6 * std::max(1.0, std::abs(ns))
             ? static_cast<long long>(rounded)
             : -1;
}

void read_integration(const ConfigNode& node, SimConfig* c) {
  node.reject_unknown_keys({"step", "substeps"});
  node.read_optional("step", &c->step_s);
  node.read_optional("substeps", &c->substeps);
  node.check(c->step_s > 0.0, "step", "must be > 0");
  node.check(c->substeps >= 1 && c->substeps <= kMaxSubsteps, "substeps",
             "must be in 1.." + std::to_string(kMaxSubsteps));
  const long long step_ns = exact_ns(c->step_s);
  node.check(
      step_ns > 0 && step_ns % c->substeps == 0, "step",
      "must be a whole number of ns divisible by substeps (" + std::to_string(c->substeps) + ")");
  node.check(c->step_s / c->substeps <= kMaxSubstepS, "substeps",
             "step / substeps must be <= 1 ms (integration at >= 1 kHz)");
}

bool on_grid(double rate_hz, std::uint64_t grid_ns) {
  const long long period_ns = exact_ns(1.0 / rate_hz);
  return period_ns > 0 && static_cast<std::uint64_t>(period_ns) % grid_ns == 0;
}

// rate_hz of `node` (if present) into *rate; its period must be a multiple of the substep.
void read_rate(const ConfigNode& node, std::uint64_t grid_ns, double* rate) {
  node.read_optional("rate_hz", rate);
  node.check(*rate > 0.0, "rate_hz", "must be > 0");
  node.check(on_grid(*rate, grid_ns), "rate_hz",
             "period 1/rate_hz must be a whole multiple of the integration substep (" +
                 std::to_string(grid_ns) + " ns)");
}

void read_imu(const ConfigNode& node, std::uint64_t grid_ns, ImuConfig* c) {
  node.reject_unknown_keys({"rate_hz", "gyro_noise_density", "gyro_random_walk",
                            "gyro_initial_bias", "accel_noise_density", "accel_random_walk",
                            "accel_initial_bias"});
  read_rate(node, grid_ns, &c->rate_hz);
  node.read_optional("gyro_noise_density", &c->gyro_noise_density);
  node.read_optional("gyro_random_walk", &c->gyro_random_walk);
  node.read_optional("gyro_initial_bias", &c->gyro_initial_bias);
  node.read_optional("accel_noise_density", &c->accel_noise_density);
  node.read_optional("accel_random_walk", &c->accel_random_walk);
  node.read_optional("accel_initial_bias", &c->accel_initial_bias);
  node.check(c->gyro_noise_density >= 0.0, "gyro_noise_density", "must be >= 0");
  node.check(c->gyro_random_walk >= 0.0, "gyro_random_walk", "must be >= 0");
  node.check(c->accel_noise_density >= 0.0, "accel_noise_density", "must be >= 0");
  node.check(c->accel_random_walk >= 0.0, "accel_random_walk", "must be >= 0");
}

void read_pose(const ConfigNode& node, std::uint64_t grid_ns, PoseSensorConfig* c) {
  node.reject_unknown_keys({"rate_hz", "position_sigma", "attitude_sigma_deg", "latency"});
  read_rate(node, grid_ns, &c->rate_hz);
  node.read_optional("position_sigma", &c->position_sigma_m);
  node.read_optional("attitude_sigma_deg", &c->attitude_sigma_deg);
  node.read_optional("latency", &c->latency_s);
  node.check(c->position_sigma_m >= 0.0, "position_sigma", "must be >= 0");
  node.check(c->attitude_sigma_deg >= 0.0, "attitude_sigma_deg", "must be >= 0");
  node.check(c->latency_s >= 0.0 && c->latency_s <= 1.0, "latency", "must be in [0, 1] s");
}

void read_sensors(const ConfigNode& node, std::uint64_t grid_ns, SimConfig* c) {
  node.reject_unknown_keys({"imu", "pose", "rotor_speeds", "ground_truth"});
  if (node.has("imu")) {
    read_imu(node.child("imu"), grid_ns, &c->imu);
  }
  if (node.has("pose")) {
    read_pose(node.child("pose"), grid_ns, &c->pose);
  }
  const std::pair<const char*, double*> rate_only[] = {{"rotor_speeds", &c->rotor_speeds_rate_hz},
                                                       {"ground_truth", &c->ground_truth_rate_hz}};
  for (const auto& [key, rate] : rate_only) {
    if (node.has(key)) {
      const ConfigNode child = node.child(key);
      child.reject_unknown_keys({"rate_hz"});
      read_rate(child, grid_ns, rate);
    }
  }
}

void read_wind(const ConfigNode& node, WindConfig* c) {
  node.reject_unknown_keys({"mean", "gusts"});
  node.read_optional("mean", &c->mean_W);
  if (!node.has("gusts")) {
    return;
  }
  const ConfigNode gusts = node.child("gusts");
  GustConfig& g = c->gusts;
  gusts.reject_unknown_keys({"enabled", "sigma", "length_scale", "airspeed"});
  gusts.read_optional("enabled", &g.enabled);
  gusts.read_optional("sigma", &g.sigma_m_s);
  gusts.read_optional("length_scale", &g.length_scale_m);
  gusts.read_optional("airspeed", &g.airspeed_m_s);
  gusts.check(all_nonnegative(g.sigma_m_s), "sigma", "must be >= 0");
  gusts.check((g.length_scale_m.array() > 0.0).all(), "length_scale", "must be > 0");
  gusts.check(g.airspeed_m_s >= 0.0, "airspeed", "must be >= 0 (0: from the mean wind)");
}

void read_aerodynamics(const ConfigNode& node, AerodynamicsConfig* c) {
  node.reject_unknown_keys({"body_drag", "rotor_drag"});
  node.read_optional("body_drag", &c->body_drag);
  node.read_optional("rotor_drag", &c->rotor_drag);
  node.check(all_nonnegative(c->body_drag), "body_drag", "must be >= 0");
  node.check(c->rotor_drag >= 0.0, "rotor_drag", "must be >= 0");
}

void read_initial(const ConfigNode& node, SimConfig* c) {
  node.reject_unknown_keys({"position", "yaw_deg"});
  node.read_optional("position", &c->initial_position_W);
  node.read_optional("yaw_deg", &c->initial_yaw_deg);
  node.check(c->initial_position_W.z() >= 0.0, "position", "z must be >= 0 (ground at z = 0)");
}

// Calls read(element) for each element of the optional sequence `key`.
template <class Read>
void for_each_in(const ConfigNode& node, const std::string& key, Read read) {
  if (!node.has(key)) {
    return;
  }
  const ConfigNode list = node.child(key);
  if (!list.is_sequence()) {
    list.fail("expected a sequence");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    read(list.at(i));
  }
}

void read_faults(const ConfigNode& node, FaultSchedule* f) {
  node.reject_unknown_keys({"rotor_loss", "motor_stop", "pose_dropout", "imu_spike", "pose_outliers"});
  if (node.has("pose_outliers")) {
    const ConfigNode o = node.child("pose_outliers");
    o.reject_unknown_keys({"fraction", "min", "max"});
    o.read_optional_in_range("fraction", &f->pose_outliers.fraction, 0.0, 1.0, "");
    o.read_optional_in_range("min", &f->pose_outliers.min_m, 0.0, 100.0, "m");
    o.read_optional_in_range("max", &f->pose_outliers.max_m, 0.0, 100.0, "m");
    o.check(f->pose_outliers.min_m <= f->pose_outliers.max_m, "max", "must be >= min");
  }
  // A rotor fault's time and rotor, checked as every fault kind on one rotor needs them.
  const auto rotor_fault = [](const ConfigNode& item, double* time_s, int* rotor_index) {
    *time_s = item.read_required<double>("time");
    *rotor_index = item.read_required<int>("rotor_index");
    item.check(*time_s >= 0.0, "time", "must be >= 0");
    item.check(*rotor_index >= 0 && *rotor_index < kMaxRotors, "rotor_index",
               "must be in 0.." + std::to_string(kMaxRotors - 1));
  };
  for_each_in(node, "rotor_loss", [f, &rotor_fault](const ConfigNode& item) {
    item.reject_unknown_keys({"time", "rotor_index", "thrust_fraction"});
    RotorLossFault fault;
    rotor_fault(item, &fault.time_s, &fault.rotor_index);
    item.read_optional("thrust_fraction", &fault.thrust_fraction);
    item.check(fault.thrust_fraction >= 0.0 && fault.thrust_fraction <= 1.0, "thrust_fraction",
               "must be in [0, 1]");
    f->rotor_losses.push_back(fault);
  });
  for_each_in(node, "motor_stop", [f, &rotor_fault](const ConfigNode& item) {
    item.reject_unknown_keys({"time", "rotor_index"});
    MotorStopFault fault;
    rotor_fault(item, &fault.time_s, &fault.rotor_index);
    f->motor_stops.push_back(fault);
  });
  for_each_in(node, "pose_dropout", [f](const ConfigNode& item) {
    item.reject_unknown_keys({"start", "duration"});
    PoseDropoutFault fault;
    fault.start_s = item.read_required<double>("start");
    fault.duration_s = item.read_required<double>("duration");
    item.check(fault.start_s >= 0.0, "start", "must be >= 0");
    item.check(fault.duration_s > 0.0, "duration", "must be > 0");
    f->pose_dropouts.push_back(fault);
  });
  for_each_in(node, "imu_spike", [f](const ConfigNode& item) {
    item.reject_unknown_keys({"time", "gyro", "accel"});
    ImuSpikeFault fault;
    fault.time_s = item.read_required<double>("time");
    item.read_optional("gyro", &fault.gyro_B);
    item.read_optional("accel", &fault.accel_B);
    item.check(fault.time_s >= 0.0, "time", "must be >= 0");
    item.check(item.has("gyro") || item.has("accel"), "gyro", "a spike needs gyro or accel");
    f->imu_spikes.push_back(fault);
  });
}

}  // namespace

std::uint64_t substep_ns(const SimConfig& config) {
  return static_cast<std::uint64_t>(std::llround(config.step_s * kNsPerS)) /
         static_cast<std::uint64_t>(config.substeps);
}

SimConfig load_sim_config(const ConfigNode& node) {
  node.reject_unknown_keys(
      {"seed", "integration", "initial", "aerodynamics", "wind", "sensors", "faults"});
  SimConfig c;
  node.read_optional("seed", &c.seed);
  if (node.has("integration")) {
    read_integration(node.child("integration"), &c);
  }
  const std::uint64_t grid_ns = substep_ns(c);
  if (node.has("initial")) {
    read_initial(node.child("initial"), &c);
  }
  if (node.has("aerodynamics")) {
    read_aerodynamics(node.child("aerodynamics"), &c.aerodynamics);
  }
  if (node.has("wind")) {
    read_wind(node.child("wind"), &c.wind);
  }
  if (node.has("sensors")) {
    read_sensors(node.child("sensors"), grid_ns, &c);
  }
  if (node.has("faults")) {
    read_faults(node.child("faults"), &c.faults);
  }
  // Rates left at their defaults must fit a changed grid too.
  const std::pair<const char*, double> rates[] = {
      {"sensors.imu.rate_hz", c.imu.rate_hz},
      {"sensors.pose.rate_hz", c.pose.rate_hz},
      {"sensors.rotor_speeds.rate_hz", c.rotor_speeds_rate_hz},
      {"sensors.ground_truth.rate_hz", c.ground_truth_rate_hz}};
  for (const auto& [key, rate] : rates) {
    node.check(on_grid(rate, grid_ns), "integration",
               "substep (" + std::to_string(grid_ns) + " ns) does not divide the period of " + key +
                   " (" + std::to_string(rate) + ")");
  }
  return c;
}

SimConfig load_sim_file(const std::string& path) {
  return load_sim_config(ConfigNode::load_file(path));
}

}  // namespace mavstack::sim
