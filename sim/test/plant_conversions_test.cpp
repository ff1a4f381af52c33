#include <gtest/gtest.h>

#include <cmath>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/paths.hpp"
#include "plant_conversions.hpp"

namespace mavstack::sim {
namespace {
// The physics takes the allocator's layout: FireFly rotor i at 30 + (i-1) 60 deg, radius l = 0.215 m,
// and the plant's reaction-torque sign (-spin) equals A's yaw row of Eq. 15, [-1 1 -1 1 -1 1].
TEST(PlantConversions, RotorsComeFromTheAllocatorsGeometry) {
  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  const auto setup = allocation::load_allocation_file(paths::data_file("vehicles/firefly.yaml"), &registry);
  const auto rotors = rotors_from_geometry(*setup.geometry, setup.vehicle);
  ASSERT_EQ(rotors.size(), 6u);
  const double yaw_row[6] = {-1, 1, -1, 1, -1, 1};
  for (int i = 0; i < 6; ++i) {
    const double angle = (30.0 + 60.0 * i) * M_PI / 180.0;
    EXPECT_NEAR(rotors[static_cast<std::size_t>(i)].position_B.x(), 0.215 * std::cos(angle), 1e-12) << i;
    EXPECT_NEAR(rotors[static_cast<std::size_t>(i)].position_B.y(), 0.215 * std::sin(angle), 1e-12) << i;
    EXPECT_EQ(-rotors[static_cast<std::size_t>(i)].spin, yaw_row[i]) << i;
    EXPECT_DOUBLE_EQ(*rotors[static_cast<std::size_t>(i)].moment_constant, 0.016);
  }
}

// Pose covariance is diagonal from the configured sigmas; a command of the wrong size is refused.
TEST(PlantConversions, PoseCovarianceAndCommandSize) {
  PoseMeasurement pose{5, 7, Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond::Identity()};
  PoseSensorConfig sensor;
  sensor.position_sigma_m = 0.01;
  sensor.attitude_sigma_deg = 0.5;
  const msg::PoseMeasurement m = to_msg(pose, sensor);
  EXPECT_EQ(m.header().stamp_ns(), 5u);  // the time it was valid, not when it was delivered
  EXPECT_DOUBLE_EQ(m.covariance()[0], 1e-4);
  EXPECT_DOUBLE_EQ(m.covariance()[35], std::pow(0.5 * M_PI / 180.0, 2));
  EXPECT_EQ(m.covariance()[1], 0.0);
  EXPECT_EQ(m.q_WB()[0], 1.0);
  msg::RotorCommand c;
  c.rotor_count(4);
  EXPECT_FALSE(to_core(c, 6).has_value());
  c.rotor_count(6);
  c.speed_rad_s()[5] = 321.0;
  const auto core = to_core(c, 6);
  ASSERT_TRUE(core.has_value());
  EXPECT_TRUE(core->armed);
  EXPECT_EQ(core->speed_rad_s[5], 321.0);
}
}  // namespace
}  // namespace mavstack::sim
