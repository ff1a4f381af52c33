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
// Plausibility ranges: generous bounds around every multicopter from a 10 g micro drone to a heavy
// lifter, so that a typo (1e300, a unit off by 1e6) is an error here and not NaN rotor speeds in the
// allocator. Each is far wider than the shipped vehicles need (0.75-2.5 kg, 838-1100 rad/s).
struct Range {
  double lo, hi;
  const char* unit;
};
constexpr Range kMass{0.01, 1000.0, "kg"};
constexpr Range kInertiaEigenvalue{1e-7, 1e3, "kg m^2"};
constexpr Range kArmLength{0.01, 10.0, "m"};
constexpr Range kGravity{1.0, 30.0, "m/s^2"};  // the Moon's 1.6 to Jupiter's 24.8
constexpr Range kForceConstant{1e-10, 1e-1, "N s^2/rad^2"};
constexpr Range kMomentConstant{1e-5, 1.0, "m"};
constexpr Range kSpeed{0.0, 1e4, "rad/s"};  // 95,000 rpm
constexpr Range kTimeConstant{1e-4, 10.0, "s"};
constexpr Range kSpeedUnitRpm{1e-3, 1e4, "rpm"};
constexpr Range kLumpedK{1e-12, 1.0, "per rad^2/s^2"};
constexpr double kMaxRotorDistance = 10.0;  // m from the centre

double read_range(const config::ConfigNode& node, const char* key, const Range& r) {
  return node.read_in_range(key, r.lo, r.hi, r.unit);
}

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
  parent.check(solver.eigenvalues().minCoeff() >= kInertiaEigenvalue.lo &&
                   solver.eigenvalues().maxCoeff() <= kInertiaEigenvalue.hi,
               "inertia",
               "principal moments must be in [" + format_number(kInertiaEigenvalue.lo) + ", " +
                   format_number(kInertiaEigenvalue.hi) + "] " + kInertiaEigenvalue.unit);
}

RotorDescription read_rotor(const config::ConfigNode& node, bool lumped) {
  node.reject_unknown_keys({"position", "spin", "moment_constant"});
  RotorDescription rotor;
  rotor.position_B = node.read_required<Eigen::Vector3d>("position");
  node.check(rotor.position_B.norm() <= kMaxRotorDistance, "position",
             "must be within " + format_number(kMaxRotorDistance) + " m of the centre");
  rotor.spin = node.read_required<int>("spin");
  node.check(rotor.spin == 1 || rotor.spin == -1, "spin",
             "must be +1 (counter-clockwise) or -1 (clockwise)");
  if (node.has("moment_constant")) {
    // In the lumped form k_wz already holds k_m; a per-rotor value would have nothing to scale.
    node.check(!lumped, "moment_constant", "not used with 'lumped' (k_wz holds k_m)");
    rotor.moment_constant = read_range(node, "moment_constant", kMomentConstant);
  }
  return rotor;
}

void read_lumped_section(const config::ConfigNode& node, VehicleDescription* d) {
  node.reject_unknown_keys({"k_wx", "k_wy", "k_wz", "k_T"});
  const char* keys[] = {"k_wx", "k_wy", "k_wz", "k_T"};
  Eigen::Vector4d k;
  for (int i = 0; i < 4; ++i) {
    k[i] = read_range(node, keys[i], kLumpedK);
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
    d->rotor_force_constant = read_range(node, "force_constant", kForceConstant);
    d->rotor_moment_constant = read_range(node, "moment_constant", kMomentConstant);
  }
  d->rotor_speed_min_rad_s = read_range(node, "speed_min", kSpeed);
  d->rotor_speed_max_rad_s = read_range(node, "speed_max", kSpeed);
  d->motor_time_constant_up_s = read_range(node, "time_constant_up", kTimeConstant);
  d->motor_time_constant_down_s = read_range(node, "time_constant_down", kTimeConstant);
  double unit_rpm = kDefaultRotorSpeedUnitRpm;
  node.read_optional_in_range("speed_unit_rpm", &unit_rpm, kSpeedUnitRpm.lo, kSpeedUnitRpm.hi,
                              kSpeedUnitRpm.unit);

  node.check(d->rotor_speed_max_rad_s > d->rotor_speed_min_rad_s, "speed_max",
             "must be > speed_min (" + format_number(d->rotor_speed_min_rad_s) + ")");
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
    d.mass_kg = read_range(node, "mass", kMass);
    d.inertia_kgm2 = read_inertia(node.child("inertia"));
    check_inertia(node, d.inertia_kgm2);
  }
  d.arm_length_m = read_range(node, "arm_length", kArmLength);
  node.read_optional_in_range("gravity", &d.gravity_m_s2, kGravity.lo, kGravity.hi, kGravity.unit);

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
