#include "mavstack/allocation/geometry.hpp"

#include <cmath>
#include <string>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "test/test_support.hpp"

namespace mavstack::allocation {
namespace {

using test::builtin_registry;
using test::setup_from;
using test::vehicle_yaml;

const char* const kBuiltins[] = {"hexa_x", "hexa_plus", "quad_x", "quad_plus", "octo_x"};
const int kBuiltinRotors[] = {6, 6, 4, 4, 8};

std::shared_ptr<const Geometry> builtin(const std::string& name) {
  GeometryRegistry registry = builtin_registry();
  return setup_from(vehicle_yaml("  geometry: " + name + "\n"), &registry).geometry;
}

// The paper's hexacopter matrix (Eq. 15, PAPER-NOTES Sec. III-C), entry by entry.
TEST(HexaX, AllocationMatrixIsThePapers) {
  const double s = 0.5;                 // sin 30 deg
  const double c = std::sqrt(3.0) / 2;  // cos 30 deg
  Eigen::Matrix<double, 4, 6> paper;
  paper << s, 1, s, -s, -1, -s,   //
      -c, 0, c, c, 0, -c,         //
      -1, 1, -1, 1, -1, 1,        //
      1, 1, 1, 1, 1, 1;
  const Eigen::MatrixXd a = builtin("hexa_x")->allocation_matrix();
  ASSERT_EQ(a.rows(), 4);
  ASSERT_EQ(a.cols(), 6);
  EXPECT_LT((a - paper).cwiseAbs().maxCoeff(), 1e-15) << a;
}

// Balanced layouts: the thrust row sums to the rotor count, the moment rows to zero, and every
// hub sits at the arm length.
TEST(BuiltinGeometries, RowsBalanceAndHubsSitAtArmLength) {
  for (std::size_t g = 0; g < std::size(kBuiltins); ++g) {
    const auto geometry = builtin(kBuiltins[g]);
    EXPECT_EQ(geometry->name(), kBuiltins[g]);
    ASSERT_EQ(geometry->rotor_count(), kBuiltinRotors[g]) << kBuiltins[g];
    const Eigen::MatrixXd a = geometry->allocation_matrix();
    const Eigen::Vector4d sums = a.rowwise().sum();
    EXPECT_LT(std::abs(sums(0)), 1e-12) << kBuiltins[g] << " roll";
    EXPECT_LT(std::abs(sums(1)), 1e-12) << kBuiltins[g] << " pitch";
    EXPECT_LT(std::abs(sums(2)), 1e-12) << kBuiltins[g] << " yaw";
    EXPECT_DOUBLE_EQ(sums(3), kBuiltinRotors[g]) << kBuiltins[g];
    for (const Rotor& rotor : geometry->rotors()) {
      EXPECT_NEAR(rotor.position_l.head<2>().norm(), 1.0, 1e-12) << kBuiltins[g];
      EXPECT_EQ(rotor.moment_factor, 1.0);
    }
    // Full authority: rank 4.
    EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(a).rank(), 4) << kBuiltins[g];
  }
}

// Rotor 1 of each layout sits where its header table says, spinning counter-clockwise.
TEST(BuiltinGeometries, FirstRotorMatchesTheDocumentedTable) {
  const double first_angle_deg[] = {30.0, 0.0, 45.0, 0.0, 22.5};
  for (std::size_t g = 0; g < std::size(kBuiltins); ++g) {
    const Rotor first = builtin(kBuiltins[g])->rotors().front();
    const double angle = first_angle_deg[g] * EIGEN_PI / 180.0;
    EXPECT_NEAR(first.position_l.x(), std::cos(angle), 1e-12) << kBuiltins[g];
    EXPECT_NEAR(first.position_l.y(), std::sin(angle), 1e-12) << kBuiltins[g];
    EXPECT_EQ(first.spin, +1) << kBuiltins[g];
  }
}

// 'generic' takes its rotors from the vehicle file: positions over l, k_m ratio as moment factor.
TEST(GenericGeometry, ScalesPositionsByArmLengthAndMomentConstants) {
  GeometryRegistry registry = builtin_registry();
  const auto setup = setup_from(vehicle_yaml("  geometry: generic\n"
                                             "  rotors:\n"
                                             "    - {position: [0.215, 0, 0.05], spin: 1}\n"
                                             "    - {position: [0, 0.43, 0], spin: -1, moment_constant: 0.032}\n"),
                                &registry);
  const std::vector<Rotor> rotors = setup.geometry->rotors();
  ASSERT_EQ(rotors.size(), 2U);
  EXPECT_NEAR((rotors[0].position_l - Eigen::Vector3d(1.0, 0.0, 0.05 / 0.215)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(rotors[1].position_l.y(), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(rotors[1].moment_factor, 2.0);  // 0.032 / 0.016
  const Eigen::MatrixXd a = setup.geometry->allocation_matrix();
  EXPECT_NEAR(a(1, 0), -1.0, 1e-12);  // pitch: -x / l
  EXPECT_NEAR(a(2, 1), 2.0, 1e-12);   // yaw: -spin * factor
}

// ring_of_rotors spaces rotors evenly and alternates the spin.
TEST(RingOfRotors, EvenSpacingAlternatingSpins) {
  const std::vector<Rotor> rotors = ring_of_rotors(3, 90.0, -1);
  ASSERT_EQ(rotors.size(), 3U);
  EXPECT_NEAR(rotors[1].position_l.x(), std::cos(210.0 * EIGEN_PI / 180.0), 1e-12);
  EXPECT_EQ(rotors[0].spin, -1);
  EXPECT_EQ(rotors[1].spin, +1);
  EXPECT_EQ(rotors[2].spin, -1);
}

}  // namespace
}  // namespace mavstack::allocation
