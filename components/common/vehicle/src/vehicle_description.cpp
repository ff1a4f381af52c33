#include "mavstack/vehicle/vehicle_description.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "mavstack/config/config_node.hpp"

namespace mavstack::vehicle {
namespace {

constexpr const char* kGenericGeometry = "generic";  // the only layout that lists its rotors
constexpr std::size_t kMaxRotors = 8;
constexpr double kDefaultRotorSpeedUnitRpm = 50.75;  // FireFly motor controllers (Eq. 19)
constexpr double kNotInLumpedForm = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kLumpedReplaces =
    "not used with 'lumped' (k of Eq. 18 replaces mass, inertia, force_constant and "
    "moment_constant)";

std::string format_number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

bool is_identifier(const std::string& text) {
  if (text.empty() || std::isdigit(static_cast<unsigned char>(text[0])) != 0) {
    return false;
  }
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') {
      return false;
    }
  }
  return true;
}

// [Ixx, Iyy, Izz] (principal axes along B, the usual case) or a full 3x3 matrix.
Eigen::Matrix3d read_inertia(const config::ConfigNode& node) {
  const bool flat = node.is_sequence() && node.size() > 0 && node.at(0).is_scalar();
  if (flat && node.size() == 3) {
    return Eigen::Matrix3d(node.as<Eigen::Vector3d>().asDiagonal());
  }
  if (flat && node.size() != 9) {
    node.fail("expected [Ixx, Iyy, Izz] or a 3x3 matrix, got " + std::to_string(node.size()) +
              " numbers");
  }
  return node.as<Eigen::Matrix3d>();
}

void check_inertia(const config::ConfigNode& parent, const Eigen::Matrix3d& inertia) {
  // Hand-written matrices are exactly symmetric; the tolerance only absorbs decimal rounding.
  const double tolerance = 1e-12 * inertia.cwiseAbs().maxCoeff();
  parent.check((inertia - inertia.transpose()).cwiseAbs().maxCoeff() <= tolerance, "inertia",
               "must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia, Eigen::EigenvaluesOnly);
  parent.check(solver.eigenvalues().minCoeff() > 0.0, "inertia", "must be positive definite");
}

RotorDescription read_rotor(const config::ConfigNode& node, bool lumped) {
  node.reject_unknown_keys({"position", "spin", "moment_constant"});
  RotorDescription rotor;
  rotor.position_B = node.read_required<Eigen::Vector3d>("position");
  rotor.spin = node.read_required<int>("spin");
  node.check(rotor.spin == 1 || rotor.spin == -1, "spin",
             "must be +1 (counter-clockwise) or -1 (clockwise)");
  if (node.has("moment_constant")) {
    // In the lumped form k_wz already holds k_m; a per-rotor value would have nothing to scale.
    node.check(!lumped, "moment_constant", "not used with 'lumped' (k_wz holds k_m)");
    rotor.moment_constant = node.read_required<double>("moment_constant");
    node.check(*rotor.moment_constant > 0.0, "moment_constant", "must be > 0");
  }
  return rotor;
}

void read_lumped_section(const config::ConfigNode& node, VehicleDescription* d) {
  node.reject_unknown_keys({"k_wx", "k_wy", "k_wz", "k_T"});
  const char* keys[] = {"k_wx", "k_wy", "k_wz", "k_T"};
  Eigen::Vector4d k;
  for (int i = 0; i < 4; ++i) {
    k[i] = node.read_required<double>(keys[i]);
    node.check(k[i] > 0.0, keys[i], "must be > 0");
  }
  d->lumped_k = k;
}

void read_rotor_section(const config::ConfigNode& node, VehicleDescription* d) {
  node.reject_unknown_keys({"force_constant", "moment_constant", "speed_min", "speed_max",
                            "time_constant_up", "time_constant_down", "speed_unit_rpm"});
  const bool lumped = d->lumped_k.has_value();
  if (lumped) {
    node.check(!node.has("force_constant"), "force_constant", kLumpedReplaces);
    node.check(!node.has("moment_constant"), "moment_constant", kLumpedReplaces);
    d->rotor_force_constant = kNotInLumpedForm;
    d->rotor_moment_constant = kNotInLumpedForm;
  } else {
    d->rotor_force_constant = node.read_required<double>("force_constant");
    d->rotor_moment_constant = node.read_required<double>("moment_constant");
    node.check(d->rotor_force_constant > 0.0, "force_constant", "must be > 0");
    node.check(d->rotor_moment_constant > 0.0, "moment_constant", "must be > 0");
  }
  d->rotor_speed_min_rad_s = node.read_required<double>("speed_min");
  d->rotor_speed_max_rad_s = node.read_required<double>("speed_max");
  d->motor_time_constant_up_s = node.read_required<double>("time_constant_up");
  d->motor_time_constant_down_s = node.read_required<double>("time_constant_down");
  double unit_rpm = kDefaultRotorSpeedUnitRpm;
  node.read_optional("speed_unit_rpm", &unit_rpm);

  node.check(d->rotor_speed_min_rad_s >= 0.0, "speed_min", "must be >= 0");
  node.check(d->rotor_speed_max_rad_s > d->rotor_speed_min_rad_s, "speed_max",
             "must be > speed_min (" + format_number(d->rotor_speed_min_rad_s) + ")");
  node.check(d->motor_time_constant_up_s > 0.0, "time_constant_up", "must be > 0");
  node.check(d->motor_time_constant_down_s > 0.0, "time_constant_down", "must be > 0");
  node.check(unit_rpm > 0.0, "speed_unit_rpm", "must be > 0");
  d->rotor_speed_unit_rad_s = unit_rpm / 60.0 * 2.0 * EIGEN_PI;  // Eq. 19
}

void read_allocation_section(const config::ConfigNode& node, VehicleDescription* d) {
  node.reject_unknown_keys({"geometry", "library", "params", "rotors", "failed_rotors"});
  d->geometry = node.read_required<std::string>("geometry");
  node.check(is_identifier(d->geometry), "geometry",
             "must be an identifier (letters, digits, '_'), got '" + d->geometry + "'");
  node.read_optional("library", &d->geometry_library);
  // params belong to the geometry plugin, which validates them when it is created.
  node.check(!node.has("params") || node.child("params").is_map(), "params", "expected a map");
  if (node.read_optional("failed_rotors", &d->failed_rotors)) {
    std::vector<int> sorted = d->failed_rotors;
    std::sort(sorted.begin(), sorted.end());
    node.check(sorted.empty() || (sorted.front() >= 1 && sorted.back() <= static_cast<int>(kMaxRotors)),
               "failed_rotors", "rotor numbers run from 1 to " + std::to_string(kMaxRotors));
    node.check(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end(), "failed_rotors",
               "lists a rotor twice");
  }

  const bool generic = d->geometry == kGenericGeometry;
  if (!node.has("rotors")) {
    node.check(!generic, "rotors", "geometry 'generic' needs a list of rotors");
    return;
  }
  node.check(generic, "rotors",
             "only geometry 'generic' takes rotors; '" + d->geometry + "' computes its own");
  const config::ConfigNode rotors = node.child("rotors");
  if (!rotors.is_sequence()) {
    rotors.fail("expected a sequence of rotors");
  }
  if (rotors.size() < 1 || rotors.size() > kMaxRotors) {
    rotors.fail("expected 1 to " + std::to_string(kMaxRotors) + " rotors, got " +
                std::to_string(rotors.size()));
  }
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    d->rotors.push_back(read_rotor(rotors.at(i), d->lumped_k.has_value()));
  }
}

}  // namespace

VehicleDescription load_vehicle_description(const config::ConfigNode& node) {
  node.reject_unknown_keys(
      {"name", "mass", "inertia", "arm_length", "gravity", "rotor", "allocation", "lumped"});
  VehicleDescription d;
  d.name = node.read_required<std::string>("name");
  node.check(!d.name.empty(), "name", "must not be empty");
  if (node.has("lumped")) {
    node.check(!node.has("mass"), "mass", kLumpedReplaces);
    node.check(!node.has("inertia"), "inertia", kLumpedReplaces);
    read_lumped_section(node.child("lumped"), &d);
    d.mass_kg = kNotInLumpedForm;
    d.inertia_kgm2.setConstant(kNotInLumpedForm);
  } else {
    d.mass_kg = node.read_required<double>("mass");
    d.inertia_kgm2 = read_inertia(node.child("inertia"));
    node.check(d.mass_kg > 0.0, "mass", "must be > 0");
    check_inertia(node, d.inertia_kgm2);
  }
  d.arm_length_m = node.read_required<double>("arm_length");
  node.read_optional("gravity", &d.gravity_m_s2);
  node.check(d.arm_length_m > 0.0, "arm_length", "must be > 0");
  node.check(d.gravity_m_s2 > 0.0, "gravity", "must be > 0");

  read_rotor_section(node.child("rotor"), &d);
  read_allocation_section(node.child("allocation"), &d);
  return d;
}

VehicleDescription load_vehicle_file(const std::string& path) {
  return load_vehicle_description(config::ConfigNode::load_file(path));
}

Eigen::Vector4d lumped_parameters(const VehicleDescription& vehicle) {
  if (vehicle.lumped_k) {
    return *vehicle.lumped_k;
  }
  const double l = vehicle.arm_length_m;
  const double k_n = vehicle.rotor_force_constant;
  const Eigen::Vector3d inertia = vehicle.inertia_kgm2.diagonal();  // see the header: diagonal only
  return {l * k_n / inertia.x(), l * k_n / inertia.y(),
          k_n * vehicle.rotor_moment_constant / inertia.z(), k_n / vehicle.mass_kg};  // Eqs. 16-18
}

}  // namespace mavstack::vehicle
