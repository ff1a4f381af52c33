#include "mavstack/allocation/allocator.hpp"

#include <cmath>
#include <random>
#include <string>

#include <Eigen/LU>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "test/test_support.hpp"

namespace mavstack::allocation {
namespace {

using test::builtin_registry;
using test::setup_from;
using test::vehicle_yaml;

constexpr unsigned kSeed = 20130503;  // fixed seed: a failure is reproducible
constexpr int kCases = 200;
constexpr double kExact = 1e-9;       // on requests in normalized units (n^2 / n_max^2)
// FireFly (deploy/vehicles/firefly.yaml): k of Eqs. 16-18 and the rotor limits.
constexpr double kL = 0.215, kKn = 8.54858e-06, kKm = 0.016, kMass = 1.5, kG = 9.81;
constexpr double kIxx = 0.0347563, kIyy = 0.0458929, kIzz = 0.0977;
constexpr double kNMin = 100.0, kNMax = 838.0;
const Eigen::Vector4d kK(kL * kKn / kIxx, kL * kKn / kIyy, kKn * kKm / kIzz, kKn / kMass);

AllocationSetup setup_of(const std::string& allocation_lines) {
  GeometryRegistry registry = builtin_registry();
  return setup_from(vehicle_yaml(allocation_lines), &registry);
}

Allocator allocator_of(const std::string& geometry) {
  return make_allocator(setup_of("  geometry: " + geometry + "\n"));
}

// Difference of two requests in normalized units (n^2 / n_max^2) per row.
Eigen::Vector4d normalized(const Eigen::Vector4d& u) { return u.cwiseQuotient(kK) / (kNMax * kNMax); }

// A request some n^2 strictly inside the limits produces: feasible by construction.
Eigen::Vector4d random_feasible_request(std::mt19937& rng, const Allocator& allocator) {
  std::uniform_real_distribution<double> w(kNMin * kNMin * 1.01, kNMax * kNMax * 0.99);
  RotorVector n_squared(allocator.rotor_count());
  for (int i = 0; i < allocator.rotor_count(); ++i) {
    n_squared(i) = allocator.failed_rotors()[static_cast<std::size_t>(i)] ? 0.0 : w(rng);
  }
  return allocator.request_from(n_squared);
}

void expect_within_limits(const AllocationResult& r, const Allocator& allocator, const std::string& what) {
  for (int i = 0; i < allocator.rotor_count(); ++i) {
    if (allocator.failed_rotors()[static_cast<std::size_t>(i)]) {
      EXPECT_EQ(r.rotor_speeds_rad_s(i), 0.0) << what << " rotor " << i + 1;
    } else {
      EXPECT_GE(r.rotor_speeds_rad_s(i), kNMin * (1 - 1e-12)) << what << " rotor " << i + 1;
      EXPECT_LE(r.rotor_speeds_rad_s(i), kNMax * (1 + 1e-12)) << what << " rotor " << i + 1;
    }
    EXPECT_NEAR(r.rotor_speeds_rad_s(i) * r.rotor_speeds_rad_s(i), r.rotor_speeds_squared(i),
                1e-6 * kNMax * kNMax);
  }
}

const char* const kGeometries[] = {"hexa_x", "hexa_plus", "quad_x", "quad_plus", "octo_x"};

// A random balanced-or-not layout for 'generic': 4 to 8 rotors anywhere within 2 l.
std::string random_generic(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(4, 8);
  std::uniform_real_distribution<double> coordinate(-2.0 * kL, 2.0 * kL);
  std::uniform_real_distribution<double> factor(0.5, 2.0);
  std::string yaml = "  geometry: generic\n  rotors:\n";
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    yaml += "    - {position: [" + std::to_string(coordinate(rng)) + ", " +
            std::to_string(coordinate(rng)) + ", 0], spin: " + (i % 2 == 0 ? "1" : "-1") +
            ", moment_constant: " + std::to_string(kKm * factor(rng)) + "}\n";
  }
  return yaml;
}

// Inside the envelope allocation is exact: Eq. (18) applied to n gives back the requested u_i.
TEST(Allocator, ReproducesRandomFeasibleRequestsOnEveryGeometry) {
  std::mt19937 rng(kSeed);
  std::vector<std::string> layouts;
  for (const char* g : kGeometries) layouts.push_back(std::string("  geometry: ") + g + "\n");
  for (int i = 0; i < 10; ++i) layouts.push_back(random_generic(rng));
  for (const std::string& layout : layouts) {
    const Allocator allocator = make_allocator(setup_of(layout));
    for (int i = 0; i < kCases; ++i) {
      const Eigen::Vector4d u_i = random_feasible_request(rng, allocator);
      const AllocationResult r = allocator.allocate(u_i);  // Eq. (17)
      ASSERT_FALSE(r.saturated) << layout << "case " << i;
      EXPECT_EQ(r.modified, 0U);
      EXPECT_LT(normalized(r.achieved - u_i).norm(), kExact) << layout << "case " << i << ", seed " << kSeed;
      EXPECT_LT(normalized(allocator.request_from(r.rotor_speeds_squared) - r.achieved).norm(), 1e-12);
      expect_within_limits(r, allocator, layout);
    }
  }
}

// Inside the limits the solution is the minimum-norm one: it matches an independent complete
// orthogonal decomposition solve and has no component in the null space of A.
TEST(Allocator, SolutionIsMinimumNorm) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> moment(-5.0, 5.0);
  std::uniform_real_distribution<double> thrust(0.8 * kG, 1.2 * kG);
  for (const char* g : kGeometries) {
    const Allocator allocator = allocator_of(g);
    const Eigen::MatrixXd a = allocator.allocation_matrix();
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(a);
    const Eigen::MatrixXd null_space = Eigen::FullPivLU<Eigen::MatrixXd>(a).kernel();
    int checked = 0;
    for (int i = 0; i < kCases; ++i) {
      const Eigen::Vector4d u_i(moment(rng), moment(rng), 0.2 * moment(rng), thrust(rng));
      const AllocationResult r = allocator.allocate(u_i);
      if (r.used_null_space || r.saturated) continue;
      ++checked;
      const Eigen::VectorXd expected = cod.solve(Eigen::Vector4d(u_i.cwiseQuotient(kK)));
      EXPECT_LT((Eigen::VectorXd(r.rotor_speeds_squared) - expected).norm(), 1e-9 * expected.norm()) << g;
      if (a.cols() > 4) {
        EXPECT_LT((null_space.transpose() * Eigen::VectorXd(r.rotor_speeds_squared)).norm(),
                  1e-9 * expected.norm()) << g;
      }
    }
    EXPECT_GT(checked, kCases / 2) << g;
  }
}

// When the minimum-norm n^2 leaves the limits but some n^2 within them meets u_i, the null space
// of A finds it: u_i stays exact and nothing is reported saturated.
TEST(Allocator, NullSpaceRecoveryKeepsRequestExact) {
  for (const char* g : {"hexa_x", "octo_x"}) {
    const Allocator allocator = allocator_of(g);
    const Eigen::MatrixXd a = allocator.allocation_matrix();
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(a);
    std::mt19937 rng(kSeed);
    std::uniform_int_distribution<int> level(0, 2);  // n_min^2, n_max^2 or halfway
    const double levels[] = {kNMin * kNMin, kNMax * kNMax, 0.5 * (kNMin * kNMin + kNMax * kNMax)};
    int recovered = 0;
    for (int i = 0; i < kCases; ++i) {
      RotorVector n_squared(allocator.rotor_count());
      for (int j = 0; j < n_squared.size(); ++j) n_squared(j) = levels[level(rng)];
      const Eigen::Vector4d u_i = allocator.request_from(n_squared);
      const Eigen::VectorXd minimum_norm = cod.solve(Eigen::Vector4d(u_i.cwiseQuotient(kK)));
      const bool outside = (minimum_norm.array() < kNMin * kNMin * (1 - 1e-9)).any() ||
                           (minimum_norm.array() > kNMax * kNMax * (1 + 1e-9)).any();
      if (!outside) continue;
      ++recovered;
      const AllocationResult r = allocator.allocate(u_i);
      EXPECT_TRUE(r.used_null_space) << g << " case " << i;
      EXPECT_FALSE(r.saturated) << g << " case " << i;
      EXPECT_LT(normalized(r.achieved - u_i).norm(), kExact) << g << " case " << i;
      expect_within_limits(r, allocator, g);
    }
    EXPECT_GT(recovered, 10) << g;  // the test must actually exercise the recovery
  }
}

// Yaw is given up first: at hover with an unattainable yaw request, roll, pitch and thrust stay
// exact and yaw goes to the largest attainable value. For hexa_x that is 3 (a - b) k_wz with the
// CW triangle at a = min(n_max^2, S/3 - n_min^2) and the CCW one at b = S/3 - a, S = g / k_T.
TEST(AllocatorSaturation, YawGivenUpFirst) {
  const Allocator allocator = allocator_of("hexa_x");
  const double s = kG / kK(3);
  const double a = std::min(kNMax * kNMax, s / 3 - kNMin * kNMin);
  const double b = s / 3 - a;
  const double yaw_max = 3 * (a - b) * kK(2);
  for (const double sign : {1.0, -1.0}) {
    const AllocationResult r = allocator.allocate(Eigen::Vector4d(0, 0, sign * 10.0, kG));
    EXPECT_TRUE(r.saturated);
    EXPECT_EQ(r.modified, kModifiedYaw);
    EXPECT_NEAR(r.achieved(2), sign * yaw_max, 1e-9 * yaw_max);
    EXPECT_LT(normalized(r.achieved - Eigen::Vector4d(0, 0, r.achieved(2), kG)).norm(), kExact);
    expect_within_limits(r, allocator, "hexa_x");
  }
}

// Whenever roll, pitch and thrust alone are attainable they are met exactly, whatever yaw asks.
TEST(AllocatorSaturation, RollPitchThrustExactWheneverTheyAloneAreFeasible) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> yaw(-30.0, 30.0);
  for (const char* g : kGeometries) {
    const Allocator allocator = allocator_of(g);
    for (int i = 0; i < kCases; ++i) {
      Eigen::Vector4d u_i = random_feasible_request(rng, allocator);
      u_i(2) = yaw(rng);
      const AllocationResult r = allocator.allocate(u_i);
      const Eigen::Vector4d error = normalized(r.achieved - u_i);
      EXPECT_LT(std::abs(error(0)) + std::abs(error(1)) + std::abs(error(3)), kExact) << g << " case " << i;
      EXPECT_EQ(r.modified & ~kModifiedYaw, 0U) << g << " case " << i;
      EXPECT_EQ(r.saturated, std::abs(error(2)) > kExact) << g << " case " << i;
      EXPECT_LE(std::abs(r.achieved(2)), std::abs(u_i(2)) + 1e-9);  // toward attainable, not beyond
      expect_within_limits(r, allocator, g);
    }
  }
}

// Roll and pitch come next: scaled together, so the direction of the request is kept, while
// thrust stays exact.
TEST(AllocatorSaturation, RollPitchScaledTogetherBeforeThrust) {
  const Allocator allocator = allocator_of("hexa_x");
  const Eigen::Vector4d u_i(400.0, -300.0, 0.0, kG);
  const AllocationResult r = allocator.allocate(u_i);
  EXPECT_TRUE(r.saturated);
  EXPECT_NE(r.modified & kModifiedRollPitch, 0U);
  EXPECT_EQ(r.modified & kModifiedThrust, 0U);
  const double scale = r.achieved(0) / u_i(0);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(scale, 1.0);
  EXPECT_NEAR(r.achieved(1) / u_i(1), scale, 1e-9);
  EXPECT_NEAR(r.achieved(3), kG, 1e-9 * kG);
  expect_within_limits(r, allocator, "hexa_x");
}

// Thrust goes last: beyond the rotors' reach it is clamped to k_T * N * n_max^2 (or n_min^2).
TEST(AllocatorSaturation, ThrustClampedLast) {
  for (const char* g : kGeometries) {
    const Allocator allocator = allocator_of(g);
    const double n = allocator.rotor_count();
    const AllocationResult high = allocator.allocate(Eigen::Vector4d(0, 0, 0, 5 * kG));
    EXPECT_NE(high.modified & kModifiedThrust, 0U) << g;
    EXPECT_NEAR(high.achieved(3), kK(3) * n * kNMax * kNMax, 1e-9 * kG) << g;
    EXPECT_NEAR(high.rotor_speeds_rad_s.minCoeff(), kNMax, 1e-6) << g;
    const AllocationResult low = allocator.allocate(Eigen::Vector4d(1.0, 0, 0, 0));
    EXPECT_NE(low.modified & kModifiedThrust, 0U) << g;
    EXPECT_NEAR(low.achieved(3), kK(3) * n * kNMin * kNMin, 1e-9 * kG) << g;
    EXPECT_NEAR(low.rotor_speeds_rad_s.maxCoeff(), kNMin, 1e-6) << g;
  }
}

// Losing rotor 1 of the FireFly (Sec. III-C layout): hover stays feasible on five rotors, the
// opposite rotor 4 idles, and yaw becomes one-sided. From the five remaining rows of Eq. (15):
// pitch = 0 gives n6^2 = n3^2 + n4^2, roll = 0 gives n2^2 = n4^2 + n5^2, so yaw = 3 k_wz n4^2 >=
// 3 k_wz n_min^2 > 0: zero yaw is out of reach and the allocator must say so.
TEST(AllocatorFailure, HexaXHoversOnFiveRotorsWithOneSidedYaw) {
  Allocator allocator = allocator_of("hexa_x");
  EXPECT_EQ(allocator.attainable().axes, kAllAxes);
  allocator.set_failed_rotors({true, false, false, false, false, false});
  const double yaw_min = 3 * kK(2) * kNMin * kNMin;

  EXPECT_EQ(allocator.attainable().axes, kAxisRoll | kAxisPitch | kAxisThrust);
  EXPECT_NEAR(allocator.attainable().min(2), yaw_min, 1e-9 * yaw_min);
  EXPECT_GT(allocator.attainable().max(2), yaw_min);
  EXPECT_EQ(allocator.pseudo_inverse().row(0).norm(), 0.0);

  const AllocationResult r = allocator.allocate(Eigen::Vector4d(0, 0, 0, kG));
  EXPECT_EQ(r.attainable_axes, kAxisRoll | kAxisPitch | kAxisThrust);
  EXPECT_EQ(r.rotor_speeds_rad_s(0), 0.0);
  EXPECT_NEAR(r.rotor_speeds_rad_s(3), kNMin, 1e-3);  // opposite rotor at idle
  // Least norm within that family (n4^2 = n_min^2, 3 n4^2 + 2 n3^2 + 2 n5^2 = S = g / k_T):
  // n3^2 = n5^2 = (S - 3 n_min^2) / 4 and n2^2 = n6^2 = n3^2 + n_min^2, nobody at n_max.
  const double side = (kG / kK(3) - 3 * kNMin * kNMin) / 4;
  const double expected[] = {0.0, side + kNMin * kNMin, side, kNMin * kNMin, side, side + kNMin * kNMin};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(r.rotor_speeds_squared(i), expected[i], 1e-6 * kNMax * kNMax) << "rotor " << i + 1;
  }
  EXPECT_NEAR(r.achieved(2), yaw_min, 1e-9 * yaw_min);
  EXPECT_EQ(r.modified, kModifiedYaw);
  EXPECT_LT(normalized(r.achieved - Eigen::Vector4d(0, 0, r.achieved(2), kG)).norm(), kExact);
  expect_within_limits(r, allocator, "hexa_x, rotor 1 lost");

  // The same failure from the vehicle file.
  const Allocator from_file = make_allocator(setup_of("  geometry: hexa_x\n  failed_rotors: [1]\n"));
  EXPECT_LT((from_file.allocate(Eigen::Vector4d(0, 0, 0, kG)).rotor_speeds_rad_s - r.rotor_speeds_rad_s).norm(), 1e-6);

  // Repairing restores full authority and the minimum-norm hover.
  allocator.set_failed_rotors(std::vector<bool>(6, false));
  EXPECT_EQ(allocator.attainable().axes, kAllAxes);
  EXPECT_FALSE(allocator.allocate(Eigen::Vector4d(0, 0, 0, kG)).saturated);
}

// With a rotor lost, random requests attainable by the five left are still met exactly.
TEST(AllocatorFailure, ReallocatesRandomFeasibleRequests) {
  std::mt19937 rng(kSeed);
  Allocator allocator = allocator_of("hexa_x");
  for (int lost = 0; lost < 6; ++lost) {
    std::vector<bool> failed(6, false);
    failed[static_cast<std::size_t>(lost)] = true;
    allocator.set_failed_rotors(failed);
    for (int i = 0; i < kCases / 4; ++i) {
      const Eigen::Vector4d u_i = random_feasible_request(rng, allocator);
      const AllocationResult r = allocator.allocate(u_i);
      EXPECT_FALSE(r.saturated) << "lost " << lost + 1 << " case " << i;
      EXPECT_LT(normalized(r.achieved - u_i).norm(), kExact) << "lost " << lost + 1 << " case " << i;
      expect_within_limits(r, allocator, "hexa_x lost " + std::to_string(lost + 1));
    }
  }
}

// A quadrotor that loses a rotor cannot hold roll = pitch = 0 (the opposite rotor would need
// n = 0 < n_min): no axis is reported attainable, yet the command stays within the limits and
// thrust, the highest priority, is still met.
TEST(AllocatorFailure, QuadLosingARotorReportsNoFullAuthority) {
  Allocator allocator = allocator_of("quad_x");
  allocator.set_failed_rotors({false, true, false, false});
  EXPECT_EQ(allocator.attainable().axes, 0U);
  const AllocationResult r = allocator.allocate(Eigen::Vector4d(0, 0, 0, kG));
  EXPECT_TRUE(r.saturated);
  EXPECT_NEAR(r.achieved(3), kG, 1e-6 * kG);
  expect_within_limits(r, allocator, "quad_x lost 2");
}

// Odd inputs get the documented fallbacks, never an exception or a NaN.
TEST(Allocator, NonFiniteRequestIdlesAndAllFailedStops) {
  Allocator allocator = allocator_of("quad_x");
  const AllocationResult idle = allocator.allocate(Eigen::Vector4d(0, NAN, 0, kG));
  EXPECT_TRUE(idle.saturated);
  EXPECT_NEAR(idle.rotor_speeds_rad_s.maxCoeff(), kNMin, 1e-9);
  EXPECT_NEAR(idle.rotor_speeds_rad_s.minCoeff(), kNMin, 1e-9);
  allocator.set_failed_rotors(std::vector<bool>(4, true));
  EXPECT_EQ(allocator.attainable().axes, 0U);
  const AllocationResult stopped = allocator.allocate(Eigen::Vector4d(0, 0, 0, kG));
  EXPECT_EQ(stopped.rotor_speeds_rad_s.norm(), 0.0);
  EXPECT_TRUE(stopped.saturated);
  EXPECT_THROW(allocator.set_failed_rotors({true}), std::invalid_argument);
}

// Huge finite requests (near DBL_MAX once divided by k) saturate like large ones: finite speeds within the
// limits, roll and pitch scaled together with their direction kept (fuzz_allocator found NaN speeds).
TEST(AllocatorSaturation, HugeFiniteRequestsSaturateWithinLimits) {
  for (const char* g : kGeometries) {
    Allocator allocator = allocator_of(g);
    for (const double huge : {1e30, 1e300, -4.9e304, 1.7e308}) {
      for (const Eigen::Vector4d& u_i : {Eigen::Vector4d(huge, 0.009, 0.065, 0.0), Eigen::Vector4d(huge, -huge / 2, 0, kG),
                                         Eigen::Vector4d(0, 0, huge, kG), Eigen::Vector4d(0, 0, 0, huge)}) {
        const AllocationResult r = allocator.allocate(u_i);
        EXPECT_TRUE(r.saturated) << g << " " << u_i.transpose();
        EXPECT_TRUE(r.achieved.allFinite()) << g << " " << u_i.transpose();
        expect_within_limits(r, allocator, g);
        if (u_i(1) != 0.0 && std::abs(u_i(1)) > 1.0 && r.achieved(0) != 0.0) {
          EXPECT_NEAR(r.achieved(1) / r.achieved(0), u_i(1) / u_i(0), 1e-6) << g;
        }
      }
    }
  }
}

// The lumped form (firefly_lumped.yaml, the paper's identified k) hovers at sum n^2 = g / k_T.
TEST(Allocator, LumpedFireFlyHovers) {
  GeometryRegistry registry = builtin_registry();
  const AllocationSetup setup = load_allocation_file(test::kVehiclesDir + "/firefly_lumped.yaml", &registry);
  const Allocator allocator = make_allocator(setup);
  EXPECT_EQ(allocator.parameters().k, Eigen::Vector4d(5.5e-5, 4.5e-5, 2.5e-6, 6.7e-6));
  const AllocationResult r = allocator.allocate(Eigen::Vector4d(0, 0, 0, kG));
  EXPECT_FALSE(r.saturated);
  EXPECT_NEAR(r.rotor_speeds_squared.sum(), kG / 6.7e-6, 1e-6);
  EXPECT_NEAR(r.rotor_speeds_rad_s.maxCoeff() - r.rotor_speeds_rad_s.minCoeff(), 0.0, 1e-9);
}

// Every shipped vehicle file builds an allocator that hovers without saturating.
TEST(Allocator, ShippedVehiclesHover) {
  for (const char* file : {"firefly", "firefly_lumped", "quad_x", "octo_x", "quad_generic_example"}) {
    GeometryRegistry registry = builtin_registry();
    const AllocationSetup setup = load_allocation_file(test::kVehiclesDir + "/" + file + ".yaml", &registry);
    const Allocator allocator = make_allocator(setup);
    const AllocationResult r = allocator.allocate(Eigen::Vector4d(0, 0, 0, setup.vehicle.gravity_m_s2));
    EXPECT_FALSE(r.saturated) << file;
    EXPECT_EQ(r.attainable_axes, kAllAxes) << file;
  }
}

// Bad parameters are refused at construction.
TEST(Allocator, RejectsBadParameters) {
  const auto geometry = setup_of("  geometry: quad_x\n").geometry;
  EXPECT_THROW(Allocator(*geometry, {Eigen::Vector4d(1, 1, 0, 1), 0, 1, 9.81}), std::invalid_argument);
  EXPECT_THROW(Allocator(*geometry, {Eigen::Vector4d::Ones(), 2, 1, 9.81}), std::invalid_argument);
  EXPECT_THROW(Allocator(*geometry, {Eigen::Vector4d::Ones(), 0, 1, 0}), std::invalid_argument);
}

// The vehicle loader's plausibility ranges are what keeps the allocator finite: a vehicle at any corner of
// them (each value at its lowest or highest accepted) allocates hover, zero and extreme requests to finite
// rotor speeds within the limits, with a finite achieved wrench, on every built-in layout.
TEST(Allocator, FiniteAtEveryCornerOfThePlausibleRanges) {
  struct Corner {
    const char* key;
    const char* lo;
    const char* hi;
  };
  const Corner corners[] = {{"mass", "0.01", "1000"},         {"inertia", "[1e-7, 1e-7, 1e-7]", "[1e3, 1e3, 1e3]"},
                            {"arm_length", "0.01", "10"},     {"force_constant", "1e-10", "0.1"},
                            {"moment_constant", "1e-5", "1"}, {"speed_max", "1e-3", "1e4"},
                            {"gravity", "1", "30"}};
  constexpr int kCorners = 1 << 7;
  std::mt19937 rng(kSeed);
  std::normal_distribution<double> huge(0.0, 1e12);
  int checked = 0;
  for (int bits = 0; bits < kCorners; ++bits) {
    std::string value[7];
    for (int i = 0; i < 7; ++i) value[i] = (bits >> i & 1) ? corners[i].hi : corners[i].lo;
    for (const char* geometry : kGeometries) {
      const std::string yaml = "name: corner\nmass: " + value[0] + "\ninertia: " + value[1] +
                               "\narm_length: " + value[2] + "\ngravity: " + value[6] +
                               "\nrotor:\n  force_constant: " + value[3] + "\n  moment_constant: " +
                               value[4] + "\n  speed_min: 0\n  speed_max: " + value[5] +
                               "\n  time_constant_up: 0.0125\n  time_constant_down: 0.025\nallocation:\n"
                               "  geometry: " + geometry + "\n";
      GeometryRegistry registry = builtin_registry();
      const Allocator allocator = make_allocator(setup_from(yaml, &registry));
      const double n_max = allocator.parameters().rotor_speed_max_rad_s;
      const Eigen::Vector4d requests[] = {
          Eigen::Vector4d(0, 0, 0, allocator.parameters().hover_thrust_m_s2), Eigen::Vector4d::Zero(),
          Eigen::Vector4d(huge(rng), huge(rng), huge(rng), huge(rng)), Eigen::Vector4d::Constant(-1e300),
          Eigen::Vector4d::Constant(1e300)};
      for (const Eigen::Vector4d& u : requests) {
        const AllocationResult r = allocator.allocate(u);
        const std::string what = std::string(geometry) + " corner " + std::to_string(bits);
        ASSERT_TRUE(r.rotor_speeds_rad_s.allFinite()) << what;
        ASSERT_TRUE(r.achieved.allFinite()) << what;
        EXPECT_GE(r.rotor_speeds_rad_s.minCoeff(), 0.0) << what;
        EXPECT_LE(r.rotor_speeds_rad_s.maxCoeff(), n_max * (1 + 1e-12)) << what;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, kCorners * 5 * 5);
}

}  // namespace
}  // namespace mavstack::allocation
