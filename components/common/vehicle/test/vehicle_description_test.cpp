#include "mavstack/vehicle/vehicle_description.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"

namespace mavstack::vehicle {
namespace {

using config::ConfigError;
using config::ConfigNode;

constexpr const char* kName = "v.yaml";
constexpr double kPi = 3.14159265358979323846;
const std::string kVehiclesDir = paths::data_file("vehicles");

// Line numbers in the tests below refer to these documents (line 1 is "name: ..."). In the
// rotor lines "    - {" is 7 characters, so "position" starts at column 8 and its '[' at 18.
constexpr const char* kHexa = R"(name: test_hexa
mass: 1.5
inertia: [0.0347563, 0.0458929, 0.0977]
arm_length: 0.215
rotor:
  force_constant: 8.54858e-06
  moment_constant: 0.016
  speed_min: 100
  speed_max: 838
  time_constant_up: 0.0125
  time_constant_down: 0.025
allocation:
  geometry: hexa_x
)";

constexpr const char* kGeneric = R"(name: test_quad
mass: 1.0
inertia: [0.01, 0.01, 0.02]
arm_length: 0.17
rotor:
  force_constant: 8.54858e-06
  moment_constant: 0.016
  speed_min: 100
  speed_max: 838
  time_constant_up: 0.0125
  time_constant_down: 0.025
allocation:
  geometry: generic
  rotors:
    - {position: [0.12, -0.12, 0.0], spin: 1}
    - {position: [-0.12, 0.12, 0.0], spin: 1}
    - {position: [0.12, 0.12, 0.0], spin: -1}
    - {position: [-0.12, -0.12, 0.0], spin: -1}
)";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) {
    text += line + '\n';
  }
  return text;
}

// `doc` with its 1-based line `line` replaced by `text` (which may hold several lines).
std::string with_line(const std::string& doc, int line, const std::string& text) {
  std::vector<std::string> lines = lines_of(doc);
  lines.at(static_cast<std::size_t>(line - 1)) = text;
  return joined(lines);
}

// `doc` cut after its first `count` lines.
std::string first_lines(const std::string& doc, int count) {
  std::vector<std::string> lines = lines_of(doc);
  lines.resize(static_cast<std::size_t>(count));
  return joined(lines);
}

VehicleDescription load(const std::string& doc) {
  return load_vehicle_description(ConfigNode::load_string(doc, kName));
}

std::string error_of(const std::string& doc) {
  try {
    load(doc);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no ConfigError thrown>";
}

// A valid built-in-geometry vehicle loads every field, defaults included.
TEST(VehicleDescription, LoadsHexaWithDefaults) {
  const VehicleDescription d = load(kHexa);
  EXPECT_EQ(d.name, "test_hexa");
  EXPECT_EQ(d.mass_kg, 1.5);
  EXPECT_EQ(d.inertia_kgm2,
            Eigen::Vector3d(0.0347563, 0.0458929, 0.0977).asDiagonal().toDenseMatrix());
  EXPECT_EQ(d.arm_length_m, 0.215);
  EXPECT_EQ(d.rotor_force_constant, 8.54858e-06);
  EXPECT_EQ(d.rotor_moment_constant, 0.016);
  EXPECT_EQ(d.rotor_speed_min_rad_s, 100.0);
  EXPECT_EQ(d.rotor_speed_max_rad_s, 838.0);
  EXPECT_EQ(d.motor_time_constant_up_s, 0.0125);
  EXPECT_EQ(d.motor_time_constant_down_s, 0.025);
  EXPECT_EQ(d.geometry, "hexa_x");
  EXPECT_TRUE(d.geometry_library.empty());
  EXPECT_TRUE(d.rotors.empty());
  EXPECT_NEAR(d.rotor_speed_unit_rad_s, 50.75 / 60.0 * 2.0 * kPi, 1e-12);  // Eq. 19 default
  EXPECT_EQ(d.gravity_m_s2, 9.81);
}

// A generic layout keeps its rotors in file order.
TEST(VehicleDescription, LoadsGenericRotors) {
  const VehicleDescription d = load(kGeneric);
  ASSERT_EQ(d.rotors.size(), 4U);
  EXPECT_EQ(d.rotors[0].position_B, Eigen::Vector3d(0.12, -0.12, 0.0));
  EXPECT_EQ(d.rotors[3].position_B, Eigen::Vector3d(-0.12, -0.12, 0.0));
  EXPECT_EQ(d.rotors[0].spin, 1);
  EXPECT_EQ(d.rotors[2].spin, -1);
}

// A full symmetric positive definite inertia matrix is accepted as written.
TEST(VehicleDescription, AcceptsFullInertiaMatrix) {
  const VehicleDescription d =
      load(with_line(kHexa, 3, "inertia: [[0.03, 0.001, 0], [0.001, 0.04, 0], [0, 0, 0.09]]"));
  Eigen::Matrix3d expected;
  expected << 0.03, 0.001, 0, 0.001, 0.04, 0, 0, 0, 0.09;
  EXPECT_EQ(d.inertia_kgm2, expected);
}

// Optional keys override their defaults.
TEST(VehicleDescription, ReadsOptionalKeys) {
  std::string doc = with_line(kHexa, 11, "  time_constant_down: 0.025\n  speed_unit_rpm: 60");
  doc += "  library: libmy_geometries.so\ngravity: 9.8\n";
  const VehicleDescription d = load(doc);
  EXPECT_NEAR(d.rotor_speed_unit_rad_s, 2.0 * kPi, 1e-12);  // 60 rpm = 1 rev/s
  EXPECT_EQ(d.geometry_library, "libmy_geometries.so");
  EXPECT_EQ(d.gravity_m_s2, 9.8);
}

struct BadLine {
  int line;              // 1-based line of the base document to replace
  const char* text;      // its replacement
  const char* expected;  // whole what(); the column is where the offending value starts
};

// Each out-of-range scalar is reported at its value with its key path and the rule it breaks.
TEST(VehicleDescriptionValidation, RejectsOutOfRangeScalars) {
  const BadLine cases[] = {
      {1, "name: ''", "v.yaml:1:7: name: must not be empty"},
      {2, "mass: -1.5", "v.yaml:2:7: mass: must be in [0.01, 1000] kg, got -1.5"},
      {4, "arm_length: 0", "v.yaml:4:13: arm_length: must be in [0.01, 10] m, got 0"},
      {6, "  force_constant: -1", "v.yaml:6:19: rotor.force_constant: must be in [1e-10, 0.1] N s^2/rad^2, got -1"},
      {7, "  moment_constant: 0", "v.yaml:7:20: rotor.moment_constant: must be in [1e-05, 1] m, got 0"},
      {8, "  speed_min: -1", "v.yaml:8:14: rotor.speed_min: must be in [0, 10000] rad/s, got -1"},
      {9, "  speed_max: 100", "v.yaml:9:14: rotor.speed_max: must be > speed_min (100)"},
      {9, "  speed_max: 50", "v.yaml:9:14: rotor.speed_max: must be > speed_min (100)"},
      {10, "  time_constant_up: 0", "v.yaml:10:21: rotor.time_constant_up: must be in [0.0001, 10] s, got 0"},
      {11, "  time_constant_down: 0", "v.yaml:11:23: rotor.time_constant_down: must be in [0.0001, 10] s, got 0"},
      {11, "  time_constant_down: 0.025\n  speed_unit_rpm: -5",
       "v.yaml:12:19: rotor.speed_unit_rpm: must be in [0.001, 10000] rpm, got -5"},
      {13, "  geometry: hexa-x",
       "v.yaml:13:13: allocation.geometry: must be an identifier (letters, digits, '_'), got "
       "'hexa-x'"},
      {13, "  geometry: hexa_x\ngravity: 0", "v.yaml:14:10: gravity: must be in [1, 30] m/s^2, got 0"},
      // Absurd but finite values: rejected with the plausible range instead of NaN rotor speeds later.
      {9, "  speed_max: 1e300", "v.yaml:9:14: rotor.speed_max: must be in [0, 10000] rad/s, got 1e+300"},
      {2, "mass: 1e6", "v.yaml:2:7: mass: must be in [0.01, 1000] kg, got 1e+06"},
      {6, "  force_constant: 1e-300",
       "v.yaml:6:19: rotor.force_constant: must be in [1e-10, 0.1] N s^2/rad^2, got 1e-300"},
      {10, "  time_constant_up: 1e9", "v.yaml:10:21: rotor.time_constant_up: must be in [0.0001, 10] s, got 1e+09"},
  };
  for (const BadLine& c : cases) {
    EXPECT_EQ(error_of(with_line(kHexa, c.line, c.text)), c.expected) << "line " << c.text;
  }
}

// The inertia must be symmetric positive definite and given in one of the two shapes.
TEST(VehicleDescriptionValidation, RejectsNonSpdInertia) {
  EXPECT_EQ(error_of(with_line(kHexa, 3, "inertia: [0.03, -0.04, 0.09]")),
            "v.yaml:3:10: inertia: must be positive definite");
  EXPECT_EQ(error_of(with_line(kHexa, 3, "inertia: [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]")),
            "v.yaml:3:10: inertia: must be symmetric");
  EXPECT_EQ(error_of(with_line(kHexa, 3, "inertia: [1, 2, 3, 4]")),
            "v.yaml:3:10: inertia: expected [Ixx, Iyy, Izz] or a 3x3 matrix, got 4 numbers");
  EXPECT_EQ(error_of(with_line(kHexa, 3, "inertia: [1e9, 1e9, 1e9]")),
            "v.yaml:3:10: inertia: principal moments must be in [1e-07, 1000] kg m^2");
}

// NaN is rejected wherever a number is read, including inside sequences of the rotor list.
TEST(VehicleDescriptionValidation, RejectsNanAnywhere) {
  EXPECT_EQ(error_of(with_line(kHexa, 2, "mass: .nan")),
            "v.yaml:2:7: mass: expected a finite number, got .nan");
  EXPECT_EQ(error_of(with_line(kHexa, 3, "inertia: [0.03, .nan, 0.09]")),
            "v.yaml:3:17: inertia[1]: expected a finite number, got .nan");
  EXPECT_EQ(error_of(with_line(kHexa, 6, "  force_constant: .nan")),
            "v.yaml:6:19: rotor.force_constant: expected a finite number, got .nan");
  EXPECT_EQ(error_of(with_line(kGeneric, 15, "    - {position: [.nan, -0.12, 0.0], spin: 1}")),
            "v.yaml:15:19: allocation.rotors[0].position[0]: expected a finite number, got .nan");
}

// A misspelt key is an error at that key, listing the keys the map takes.
TEST(VehicleDescriptionValidation, RejectsUnknownKeys) {
  EXPECT_EQ(error_of(std::string(kHexa) + "masss: 1.5\n"),
            "v.yaml:14:1: unknown key 'masss' (known: name, mass, inertia, arm_length, gravity, "
            "rotor, allocation, lumped)");
  EXPECT_EQ(error_of(with_line(kHexa, 11, "  time_constant_dwn: 0.025")),
            "v.yaml:11:3: rotor: unknown key 'time_constant_dwn' (known: force_constant, "
            "moment_constant, speed_min, speed_max, time_constant_up, time_constant_down, "
            "speed_unit_rpm)");
  EXPECT_EQ(
      error_of(with_line(kGeneric, 16, "    - {position: [-0.12, 0.12, 0.0], spin: 1, x: 0}")),
      "v.yaml:16:47: allocation.rotors[1]: unknown key 'x' (known: position, spin, "
      "moment_constant)");
}

// Vehicle facts have no defaults.
TEST(VehicleDescriptionValidation, RequiresVehicleFacts) {
  EXPECT_EQ(error_of(with_line(kHexa, 4, "# arm_length left out")),
            "v.yaml:1:1: missing required key 'arm_length'");
  EXPECT_EQ(error_of(with_line(kHexa, 6, "  # force_constant left out")),
            "v.yaml:7:3: rotor: missing required key 'force_constant'");
}

// Spin is a direction, +1 or -1, reported at the rotor's own entry.
TEST(VehicleDescriptionValidation, RejectsSpinOtherThanPlusMinusOne) {
  EXPECT_EQ(error_of(with_line(kGeneric, 17, "    - {position: [0.12, 0.12, 0.0], spin: 2}")),
            "v.yaml:17:43: allocation.rotors[2].spin: must be +1 (counter-clockwise) or -1 "
            "(clockwise)");
}

// 'generic' needs a rotor list, and only 'generic' may have one.
TEST(VehicleDescriptionValidation, RotorListIffGeneric) {
  EXPECT_EQ(error_of(first_lines(kGeneric, 13)),
            "v.yaml:13:3: allocation.rotors: geometry 'generic' needs a list of rotors");
  EXPECT_EQ(error_of(std::string(kHexa) + "  rotors:\n    - {position: [0.1, 0, 0], spin: 1}\n"),
            "v.yaml:15:5: allocation.rotors: only geometry 'generic' takes rotors; 'hexa_x' "
            "computes its own");
}

// A generic layout has 1 to 8 rotors.
TEST(VehicleDescriptionValidation, RejectsMoreThanEightRotors) {
  std::string doc = first_lines(kGeneric, 14);
  for (int i = 0; i < 9; ++i) {
    doc += "    - {position: [0.1, 0.0, 0.0], spin: 1}\n";
  }
  EXPECT_EQ(error_of(doc), "v.yaml:15:5: allocation.rotors: expected 1 to 8 rotors, got 9");
  EXPECT_EQ(error_of(first_lines(kGeneric, 14) + "    []\n"),
            "v.yaml:15:5: allocation.rotors: expected 1 to 8 rotors, got 0");
}

// The shipped FireFly file holds the RotorS values.
TEST(ShippedVehicles, FireFlyHasRotorSValues) {
  const VehicleDescription d = load_vehicle_file(kVehiclesDir + "/firefly.yaml");
  EXPECT_EQ(d.name, "firefly");
  EXPECT_EQ(d.mass_kg, 1.5);
  EXPECT_EQ(d.inertia_kgm2.diagonal(), Eigen::Vector3d(0.0347563, 0.0458929, 0.0977));
  EXPECT_EQ(d.arm_length_m, 0.215);
  EXPECT_EQ(d.rotor_force_constant, 8.54858e-06);
  EXPECT_EQ(d.rotor_moment_constant, 0.016);
  EXPECT_EQ(d.rotor_speed_max_rad_s, 838.0);
  EXPECT_EQ(d.motor_time_constant_up_s, 0.0125);
  EXPECT_EQ(d.motor_time_constant_down_s, 0.025);
  EXPECT_EQ(d.geometry, "hexa_x");
  EXPECT_NEAR(d.rotor_speed_unit_rad_s, 50.75 / 60.0 * 2.0 * kPi, 1e-12);
}

// The shipped generic example lists a balanced quad: spins cancel, rotors at arm length.
TEST(ShippedVehicles, GenericExampleIsABalancedQuad) {
  const VehicleDescription d = load_vehicle_file(kVehiclesDir + "/quad_generic_example.yaml");
  EXPECT_EQ(d.geometry, "generic");
  ASSERT_EQ(d.rotors.size(), 4U);
  int spin_sum = 0;
  for (const RotorDescription& rotor : d.rotors) {
    spin_sum += rotor.spin;
    EXPECT_NEAR(rotor.position_B.norm(), d.arm_length_m, 1e-3);
  }
  EXPECT_EQ(spin_sum, 0);
}

// Every file under deploy/vehicles loads, so none of them can rot unnoticed.
TEST(ShippedVehicles, EveryFileLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kVehiclesDir)) {
    if (entry.path().extension() == ".yaml") {
      EXPECT_NO_THROW(load_vehicle_file(entry.path().string())) << entry.path();
      ++count;
    }
  }
  EXPECT_GE(count, 5);
}

// A missing file is named in the error.
TEST(ShippedVehicles, MissingFileNamesTheFile) {
  try {
    load_vehicle_file(kVehiclesDir + "/no_such_vehicle.yaml");
    FAIL() << "no ConfigError thrown";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), kVehiclesDir + "/no_such_vehicle.yaml");
  }
}

// The lumped form of Eq. 18: k, rotor limits and geometry; no mass, inertia or rotor constants.
// Line numbers below refer to this document.
constexpr const char* kLumped = R"(name: test_lumped
arm_length: 0.215
lumped:
  k_wx: 5.5e-05
  k_wy: 4.5e-05
  k_wz: 2.5e-06
  k_T: 6.7e-06
rotor:
  speed_min: 100
  speed_max: 838
  time_constant_up: 0.0125
  time_constant_down: 0.025
allocation:
  geometry: hexa_x
)";

// A lumped vehicle keeps k as written and leaves the physical fields NaN.
TEST(VehicleDescriptionLumped, LoadsKAndLeavesPhysicalFieldsNan) {
  const VehicleDescription d = load(kLumped);
  ASSERT_TRUE(d.lumped_k.has_value());
  EXPECT_EQ(*d.lumped_k, Eigen::Vector4d(5.5e-5, 4.5e-5, 2.5e-6, 6.7e-6));
  EXPECT_EQ(lumped_parameters(d), *d.lumped_k);
  EXPECT_TRUE(std::isnan(d.mass_kg));
  EXPECT_TRUE(std::isnan(d.rotor_force_constant));
  EXPECT_TRUE(d.inertia_kgm2.array().isNaN().all());
  EXPECT_EQ(d.rotor_speed_max_rad_s, 838.0);
}

// Physical form: k of Eq. 18 from Eqs. 16-17, computed here from the RotorS FireFly values.
TEST(VehicleDescriptionLumped, PhysicalFormGivesEq18K) {
  const VehicleDescription d = load(kHexa);
  EXPECT_FALSE(d.lumped_k.has_value());
  const double l = 0.215, k_n = 8.54858e-06, k_m = 0.016;
  const Eigen::Vector4d expected(l * k_n / 0.0347563, l * k_n / 0.0458929, k_n * k_m / 0.0977, k_n / 1.5);
  EXPECT_LT((lumped_parameters(d) - expected).cwiseQuotient(expected).cwiseAbs().maxCoeff(), 1e-15);
  // Off-diagonal inertia is left out of k (documented): only the diagonal counts.
  const VehicleDescription full =
      load(with_line(kHexa, 3, "inertia: [[0.0347563, 0.001, 0], [0.001, 0.0458929, 0], [0, 0, 0.0977]]"));
  EXPECT_LT((lumped_parameters(full) - expected).cwiseQuotient(expected).cwiseAbs().maxCoeff(), 1e-15);
}

// Mixing the forms is an error at the physical key; k must be complete and positive.
TEST(VehicleDescriptionLumped, RejectsMixedFormsAndBadK) {
  const std::string replaces =
      ": not used with 'lumped' (k of Eq. 18 replaces mass, inertia, force_constant and "
      "moment_constant)";
  EXPECT_EQ(error_of(with_line(kLumped, 2, "arm_length: 0.215\nmass: 1.5")), "v.yaml:3:7: mass" + replaces);
  EXPECT_EQ(error_of(with_line(kLumped, 2, "arm_length: 0.215\ninertia: [1, 1, 1]")),
            "v.yaml:3:10: inertia" + replaces);
  EXPECT_EQ(error_of(with_line(kLumped, 9, "  speed_min: 100\n  force_constant: 8e-6")),
            "v.yaml:10:19: rotor.force_constant" + replaces);
  EXPECT_EQ(error_of(with_line(kLumped, 6, "  k_wz: -2.5e-06")), "v.yaml:6:9: lumped.k_wz: must be in [1e-12, 1] per rad^2/s^2, got -2.5e-06");
  EXPECT_EQ(error_of(with_line(kLumped, 7, "  # k_T left out")),
            "v.yaml:4:3: lumped: missing required key 'k_T'");
  EXPECT_EQ(error_of(with_line(kLumped, 7, "  k_T: 6.7e-06\n  k_z: 1")),
            "v.yaml:8:3: lumped: unknown key 'k_z' (known: k_wx, k_wy, k_wz, k_T)");
  // The physical form still needs its facts.
  EXPECT_EQ(error_of(with_line(kHexa, 2, "# mass left out")), "v.yaml:1:1: missing required key 'mass'");
}

// Per-rotor moment constants scale the yaw row of a generic layout; positive, physical form only.
TEST(VehicleDescriptionLumped, PerRotorMomentConstant) {
  const VehicleDescription d =
      load(with_line(kGeneric, 15, "    - {position: [0.12, -0.12, 0.0], spin: 1, moment_constant: 0.02}"));
  ASSERT_TRUE(d.rotors[0].moment_constant.has_value());
  EXPECT_EQ(*d.rotors[0].moment_constant, 0.02);
  EXPECT_FALSE(d.rotors[1].moment_constant.has_value());
  EXPECT_EQ(error_of(with_line(kGeneric, 15, "    - {position: [0.12, -0.12, 0.0], spin: 1, moment_constant: 0}")),
            "v.yaml:15:64: allocation.rotors[0].moment_constant: must be in [1e-05, 1] m, got 0");
}

// failed_rotors: numbers from 1, each once.
TEST(VehicleDescriptionValidation, FailedRotors) {
  EXPECT_EQ(load(std::string(kHexa) + "  failed_rotors: [1, 4]\n").failed_rotors, (std::vector<int>{1, 4}));
  EXPECT_EQ(error_of(std::string(kHexa) + "  failed_rotors: [0]\n"),
            "v.yaml:14:18: allocation.failed_rotors: rotor numbers run from 1 to 8");
  EXPECT_EQ(error_of(std::string(kHexa) + "  failed_rotors: [2, 2]\n"),
            "v.yaml:14:18: allocation.failed_rotors: lists a rotor twice");
}

// The shipped lumped FireFly holds the paper's identified k (Sec. III-D).
TEST(ShippedVehicles, FireFlyLumpedHasThePapersK) {
  const VehicleDescription d = load_vehicle_file(kVehiclesDir + "/firefly_lumped.yaml");
  ASSERT_TRUE(d.lumped_k.has_value());
  EXPECT_EQ(*d.lumped_k, Eigen::Vector4d(5.5e-5, 4.5e-5, 2.5e-6, 6.7e-6));
  EXPECT_EQ(d.geometry, "hexa_x");
  EXPECT_EQ(load_vehicle_file(kVehiclesDir + "/quad_x.yaml").geometry, "quad_x");
  EXPECT_EQ(load_vehicle_file(kVehiclesDir + "/octo_x.yaml").geometry, "octo_x");
}

}  // namespace
}  // namespace mavstack::vehicle
