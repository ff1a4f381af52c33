// The live sysid component over DDS: fed the simulated excitation's imu and rotor_speeds as the plant
// node would publish them, it writes on stop a lumped vehicle file whose k are within 3 % of the truth.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/runtime/process.hpp"
#include "mavstack/sim/sim_config.hpp"
#include "mavstack/sysid/excitation.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"
#include "hosted_process.hpp"
#include "plant_conversions.hpp"

namespace mavstack {
namespace {
const std::string kVehicle = std::string(MAVSTACK_SOURCE_DIR) + "/deploy/vehicles/firefly.yaml";

TEST(SysidNode, IdentifiesKFromStreamedExcitation) {
  const std::string out = (std::filesystem::temp_directory_path() / "mavstack_sysid_node_test.yaml").string();
  std::filesystem::remove(out);
  const std::string yaml = "process: {name: sysid, domain_id: 78}\ncomponents:\n  - {name: sysid, type: sysid, config: {vehicle: " +
                           kVehicle + ", output: " + out + "}}\n";
  test::HostedProcess host(yaml);

  dds::ParticipantOptions o;
  o.domain_id = 78;
  o.name = "plant_stand_in";
  dds::Participant p(o);
  dds::Writer<msg::ImuSample> imu(p, "imu");
  dds::Writer<msg::RotorSpeeds> speeds(p, "rotor_speeds");
  ASSERT_TRUE(imu.wait_for_matched(1, 15.0));
  ASSERT_TRUE(speeds.wait_for_matched(1, 15.0));

  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  const allocation::AllocationSetup setup = allocation::load_allocation_file(kVehicle, &registry);
  sysid::ExcitationScenario scenario =
      sysid::load_excitation_file(std::string(MAVSTACK_SOURCE_DIR) + "/deploy/scenarios/excitation.yaml");
  scenario.vehicle_file = kVehicle;
  const sim::SimConfig sim_config = scenario.sim_file.empty() ? sim::SimConfig{} : sim::load_sim_file(scenario.sim_file);
  int step = 0;
  sysid::fly_excitation(sysid::plant_model(setup.vehicle, *setup.geometry), sim_config, scenario,
                        [&](const sim::StepOutputs& outputs) {
                          for (const auto& m : outputs.rotor_speeds) {
                            msg::RotorSpeeds rs = sim::to_msg(m, setup.vehicle.rotor_speed_unit_rad_s);
                            speeds.publish(rs);
                          }
                          for (const auto& s : outputs.imu) {
                            msg::ImuSample is = sim::to_msg(s);
                            imu.publish(is);
                          }
                          // Paced: a best-effort reader that falls behind loses samples (it would pair fewer).
                          if (++step % 8 == 0) std::this_thread::sleep_for(std::chrono::microseconds(400));
                        });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  host.stop();

  ASSERT_TRUE(std::filesystem::exists(out)) << "no identified vehicle file written on stop";
  const vehicle::VehicleDescription identified = vehicle::load_vehicle_file(out);
  ASSERT_TRUE(identified.lumped_k.has_value());
  const Eigen::Vector4d truth = vehicle::lumped_parameters(setup.vehicle);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((*identified.lumped_k)[i] / truth[i], 1.0, 0.03) << "k[" << i << "]";
  }
  std::filesystem::remove(out);
}
}  // namespace
}  // namespace mavstack
