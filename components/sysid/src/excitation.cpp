#include "mavstack/sysid/excitation.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "mavstack/allocation/geometry.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::sysid {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint64_t kStepNs = 1000000;  // 1 ms lockstep, as the stack's loop
// Test-only loop gains (as sim/test/closed_loop_test.cpp): position omega 2 rad/s, damping 1;
// attitude omega 12 rad/s, damping 0.8.
constexpr double kPositionGain = 4.0;
constexpr double kVelocityGain = 4.0;
// Yaw softer (omega 4 rad/s): the FireFly's yaw authority is ~2 rad/s^2 and the chirp is flown by
// its feed-forward.
const Eigen::Vector3d kAttitudeGain(144.0, 144.0, 16.0);
const Eigen::Vector3d kRateGain(19.2, 19.2, 6.4);
constexpr double kDifferenceStep = 1e-3;  // s, for the feed-forward derivatives

// Raised-cosine fade in and out over ramp_s; 0 outside [0, duration].
double envelope(double tau, double duration, double ramp) {
  if (tau < 0.0 || tau > duration) return 0.0;
  if (ramp <= 0.0) return 1.0;
  const double edge = std::min(tau, duration - tau);
  return edge >= ramp ? 1.0 : 0.5 * (1.0 - std::cos(kPi * edge / ramp));
}

double axis_angle(const AxisExcitation& a, double t) {
  const double tau = t - a.start_s;
  if (a.duration_s <= 0.0 || tau < 0.0 || tau > a.duration_s) return 0.0;
  const double df = a.frequency_end_hz - a.frequency_start_hz;
  const double phase = 2.0 * kPi * (a.frequency_start_hz * tau + 0.5 * df * tau * tau / a.duration_s);
  const double omega = 2.0 * kPi * (a.frequency_start_hz + df * tau / a.duration_s);
  return envelope(tau, a.duration_s, a.ramp_s) * a.amplitude_rad_s / omega * std::sin(phase);
}

Eigen::Vector3d vee_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

void read_axis(const config::ConfigNode& n, AxisExcitation* a) {
  n.reject_unknown_keys({"start", "duration", "amplitude", "frequency_start", "frequency_end", "ramp"});
  n.read_optional("start", &a->start_s);
  n.read_optional("duration", &a->duration_s);
  n.read_optional("amplitude", &a->amplitude_rad_s);
  n.read_optional("frequency_start", &a->frequency_start_hz);
  n.read_optional("frequency_end", &a->frequency_end_hz);
  n.read_optional("ramp", &a->ramp_s);
  n.check(a->start_s >= 0.0, "start", "must be >= 0");
  n.check(a->duration_s >= 0.0, "duration", "must be >= 0");
  n.check(a->amplitude_rad_s >= 0.0, "amplitude", "must be >= 0");
  n.check(a->frequency_start_hz > 0.0, "frequency_start", "must be > 0");
  n.check(a->frequency_end_hz > 0.0, "frequency_end", "must be > 0");
  n.check(a->ramp_s >= 0.0 && 2.0 * a->ramp_s <= std::max(a->duration_s, 0.0) + 1e-12, "ramp",
          "must be in [0, duration / 2]");
}
}  // namespace

ExcitationScenario load_excitation_scenario(const config::ConfigNode& root) {
  root.reject_unknown_keys({"excitation"});
  const config::ConfigNode node = root.child("excitation");
  node.reject_unknown_keys({"vehicle", "sim", "duration", "hover_position", "roll", "pitch", "yaw", "thrust"});
  ExcitationScenario s;
  const auto resolve = [&](const std::string& p) { return node.resolve_path(p); };
  s.vehicle_file = resolve(node.read_required<std::string>("vehicle"));
  std::string sim;
  if (node.read_optional("sim", &sim)) s.sim_file = resolve(sim);
  node.read_optional("duration", &s.duration_s);
  node.read_optional("hover_position", &s.hover_position_W);
  node.check(s.duration_s > 0.0, "duration", "must be > 0");
  node.check(s.hover_position_W.z() > 0.0, "hover_position", "z must be > 0 (starts in the air)");
  const char* const names[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    if (node.has(names[i])) read_axis(node.child(names[i]), &s.axes[static_cast<std::size_t>(i)]);
  }
  if (node.has("thrust")) {
    const config::ConfigNode t = node.child("thrust");
    t.reject_unknown_keys({"start", "duration", "amplitude", "frequency", "ramp"});
    t.read_optional("start", &s.thrust.start_s);
    t.read_optional("duration", &s.thrust.duration_s);
    t.read_optional("amplitude", &s.thrust.amplitude_m_s2);
    t.read_optional("frequency", &s.thrust.frequency_hz);
    t.read_optional("ramp", &s.thrust.ramp_s);
    t.check(s.thrust.start_s >= 0.0, "start", "must be >= 0");
    t.check(s.thrust.duration_s >= 0.0, "duration", "must be >= 0");
    t.check(s.thrust.amplitude_m_s2 >= 0.0, "amplitude", "must be >= 0");
    t.check(s.thrust.frequency_hz > 0.0, "frequency", "must be > 0");
    t.check(s.thrust.ramp_s >= 0.0 && 2.0 * s.thrust.ramp_s <= s.thrust.duration_s + 1e-12, "ramp",
            "must be in [0, duration / 2]");
  }
  return s;
}

ExcitationScenario load_excitation_file(const std::string& path) {
  return load_excitation_scenario(config::ConfigNode::load_file(path));
}

sim::PlantModel plant_model(const vehicle::VehicleDescription& vehicle, const allocation::Geometry& geometry) {
  std::vector<vehicle::RotorDescription> rotors;
  for (const allocation::Rotor& r : geometry.rotors()) {
    rotors.push_back({r.position_l * vehicle.arm_length_m, r.spin, vehicle.rotor_moment_constant * r.moment_factor});
  }
  return sim::make_plant_model(vehicle, rotors);
}

ExcitationController::ExcitationController(const sim::PlantModel& model, const ExcitationScenario& scenario)
    : model_(model), scenario_(scenario) {
  // [tau_x tau_y tau_z F] = M n^2 with the plant's rotors (see sim::RotorSpec).
  Eigen::Matrix<double, 4, Eigen::Dynamic> mix(4, static_cast<Eigen::Index>(model.rotors.size()));
  for (std::size_t i = 0; i < model.rotors.size(); ++i) {
    const sim::RotorSpec& r = model.rotors[i];
    mix.col(static_cast<Eigen::Index>(i)) << r.force_constant * r.position_B.y(),
        -r.force_constant * r.position_B.x(), -r.spin * r.moment_constant * r.force_constant, r.force_constant;
  }
  unmix_ = mix.completeOrthogonalDecomposition().pseudoInverse();
}

Eigen::Matrix3d excitation_attitude(const ExcitationScenario& s, double t) {
  const auto& a = s.axes;
  return (Eigen::AngleAxisd(axis_angle(a[2], t), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(axis_angle(a[1], t), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(axis_angle(a[0], t), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d excitation_rate_B(const ExcitationScenario& s, double t) {
  const double h = kDifferenceStep;
  return vee_log(excitation_attitude(s, t - h).transpose() * excitation_attitude(s, t + h)) / (2.0 * h);
}

double excitation_thrust_offset(const ExcitationScenario& s, double t) {
  const ThrustExcitation& e = s.thrust;
  const double tau = t - e.start_s;
  if (e.duration_s <= 0.0) return 0.0;
  return envelope(tau, e.duration_s, e.ramp_s) * e.amplitude_m_s2 * std::sin(2.0 * kPi * e.frequency_hz * tau);
}

sim::RotorCommand ExcitationController::update(const sim::GroundTruth& g) const {
  const double t = static_cast<double>(g.stamp_ns) * 1e-9;
  const Eigen::Vector3d g_W(0.0, 0.0, model_.gravity_m_s2);
  const Eigen::Vector3d a_des = kPositionGain * (scenario_.hover_position_W - g.p_W) - kVelocityGain * g.v_W + g_W;
  const Eigen::Matrix3d R = g.q_WB.toRotationMatrix();
  const Eigen::Vector3d z_des = a_des.normalized();
  const Eigen::Vector3d y_des = z_des.cross(Eigen::Vector3d::UnitX()).normalized();  // yaw 0
  Eigen::Matrix3d R_des;
  R_des << y_des.cross(z_des), y_des, z_des;
  const Eigen::Matrix3d R_ref = R_des * excitation_attitude(scenario_, t);
  const Eigen::Matrix3d E = 0.5 * (R_ref.transpose() * R - R.transpose() * R_ref);
  const Eigen::Vector3d e_R(E(2, 1), E(0, 2), E(1, 0));
  const double h = kDifferenceStep;
  const Eigen::Vector3d w_ref = excitation_rate_B(scenario_, t);
  const Eigen::Vector3d w_dot_ref = (excitation_rate_B(scenario_, t + h) - excitation_rate_B(scenario_, t - h)) / (2.0 * h);
  const Eigen::Vector3d e_w = g.w_B - R.transpose() * R_ref * w_ref;
  const Eigen::Matrix3d& I = model_.inertia_kgm2;
  const Eigen::Vector3d torque =
      I * (w_dot_ref - kAttitudeGain.cwiseProduct(e_R) - kRateGain.cwiseProduct(e_w)) + g.w_B.cross(I * g.w_B);
  const double force = model_.mass_kg * (a_des.dot(R.col(2)) + excitation_thrust_offset(scenario_, t));
  const double n2_min = model_.rotor_speed_min_rad_s * model_.rotor_speed_min_rad_s;
  const double n2_max = model_.rotor_speed_max_rad_s * model_.rotor_speed_max_rad_s;
  // Saturation keeps the thrust and scales the torque down (all axes together): clamping each
  // rotor alone would trade thrust for torque and drop (or launch) the vehicle.
  const Eigen::VectorXd base = (unmix_.col(3) * force).cwiseMax(n2_min).cwiseMin(n2_max);
  const Eigen::VectorXd delta = unmix_.leftCols<3>() * torque;
  double scale = 1.0;
  for (Eigen::Index i = 0; i < delta.size(); ++i) {
    if (base[i] + scale * delta[i] > n2_max) scale = std::max(0.0, (n2_max - base[i]) / delta[i]);
    if (base[i] + scale * delta[i] < n2_min) scale = std::max(0.0, (n2_min - base[i]) / delta[i]);
  }
  const Eigen::VectorXd n_squared = (base + scale * delta).cwiseMax(n2_min).cwiseMin(n2_max);
  sim::RotorCommand command;
  command.armed = true;
  command.speed_rad_s = n_squared.cwiseSqrt();
  return command;
}

ExcitationStats fly_excitation(const sim::PlantModel& model, const sim::SimConfig& config,
                               const ExcitationScenario& scenario,
                               const std::function<void(const sim::StepOutputs&)>& on_step) {
  sim::SimConfig c = config;
  c.initial_position_W = scenario.hover_position_W;
  sim::Plant plant(model, c);
  // In the air at rest, every rotor carrying 1/N of the weight.
  const double n_hover = std::sqrt(model.mass_kg * model.gravity_m_s2 /
                                   (static_cast<double>(model.rotors.size()) * model.rotors[0].force_constant));
  sim::PlantState start;
  start.body.p_W = scenario.hover_position_W;
  start.rotor_speed_rad_s = sim::RotorVector::Constant(static_cast<Eigen::Index>(model.rotors.size()), n_hover);
  start.landed = false;
  plant.set_state(start);
  const ExcitationController controller(model, scenario);

  ExcitationStats stats;
  stats.min_rotor_speed_rad_s = n_hover;
  stats.max_rotor_speed_rad_s = n_hover;
  sim::StepOutputs out;
  plant.sample_initial(&out);
  on_step(out);
  sim::GroundTruth last = out.ground_truth.at(0);
  const auto steps = static_cast<long>(std::llround(scenario.duration_s * 1e9 / static_cast<double>(kStepNs)));
  for (long k = 0; k < steps; ++k) {
    plant.step(kStepNs, controller.update(last), &out);
    on_step(out);
    last = out.ground_truth.at(0);
    stats.max_position_error_m = std::max(stats.max_position_error_m, (last.p_W - scenario.hover_position_W).norm());
    stats.max_rate_B = stats.max_rate_B.cwiseMax(last.w_B.cwiseAbs());
    stats.min_rotor_speed_rad_s = std::min(stats.min_rotor_speed_rad_s, last.rotor_speed_rad_s.minCoeff());
    stats.max_rotor_speed_rad_s = std::max(stats.max_rotor_speed_rad_s, last.rotor_speed_rad_s.maxCoeff());
    stats.touched_ground = stats.touched_ground || last.landed;
  }
  return stats;
}

}  // namespace mavstack::sysid
