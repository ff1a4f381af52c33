// The live sysid component over DDS: fed the simulated excitation's imu and rotor_speeds as the plant
// node would publish them, it writes on stop a lumped vehicle file whose k are within 3 % of the truth.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <vector>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/msg/status.h"
#include "mavstack/runtime/process.hpp"
#include "mavstack/sim/sim_config.hpp"
#include "mavstack/sysid/excitation.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"
#include "dds_test_util.hpp"
#include "hosted_process.hpp"
#include "plant_conversions.hpp"

namespace mavstack {
namespace {
const std::string kVehicle = paths::data_file("vehicles/firefly.yaml");
constexpr double kMatchTimeoutS = 15.0;
constexpr double kStreamTimeoutS = 5.0;  // a sample sent reaches the reader well within this

TEST(SysidNode, IdentifiesKFromStreamedExcitation) {
  const std::string out = (std::filesystem::temp_directory_path() / "mavstack_sysid_node_test.yaml").string();
  std::filesystem::remove(out);
  const std::string yaml = "process: {name: sysid, domain_id: 78, status_period_s: 0.05}\ncomponents:\n"
                           "  - {name: sysid, type: sysid, config: {vehicle: " + kVehicle + ", output: " + out + "}}\n";
  test::HostedProcess host(yaml);

  dds::ParticipantOptions o;
  o.domain_id = 78;
  o.name = "plant_stand_in";
  dds::Participant p(o);
  dds::Writer<msg::ImuSample> imu(p, "imu");
  dds::Writer<msg::RotorSpeeds> speeds(p, "rotor_speeds");
  std::atomic<std::uint64_t> taken_in{0};  // the component's count of IMU samples, from its status
  dds::Reader<msg::ComponentStatus> status(p, "status", [&](const msg::ComponentStatus& s, const dds::SampleInfo&) {
    if (s.component_name() != "sysid") return;
    for (const auto& c : s.counters()) {
      if (c.name() == "imu") taken_in = c.value();
    }
  });
  ASSERT_TRUE(imu.wait_for_matched(1, 15.0));
  ASSERT_TRUE(speeds.wait_for_matched(1, 15.0));

  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  const allocation::AllocationSetup setup = allocation::load_allocation_file(kVehicle, &registry);
  sysid::ExcitationScenario scenario =
      sysid::load_excitation_file(paths::data_file("scenarios/excitation.yaml"));
  scenario.vehicle_file = kVehicle;
  const sim::SimConfig sim_config = scenario.sim_file.empty() ? sim::SimConfig{} : sim::load_sim_file(scenario.sim_file);
  int step = 0;
  std::uint64_t imu_sent = 0;
  sysid::fly_excitation(sysid::plant_model(setup.vehicle, *setup.geometry), sim_config, scenario,
                        [&](const sim::StepOutputs& outputs) {
                          for (const auto& m : outputs.rotor_speeds) {
                            msg::RotorSpeeds rs = sim::to_msg(m, setup.vehicle.rotor_speed_unit_rad_s);
                            speeds.publish(rs);
                          }
                          for (const auto& s : outputs.imu) {
                            msg::ImuSample is = sim::to_msg(s);
                            imu.publish(is);
                            ++imu_sent;
                          }
                          // Paced: a best-effort reader that falls behind loses samples (it would pair fewer).
                          if (++step % 8 == 0) std::this_thread::sleep_for(std::chrono::microseconds(400));
                        });
  // Stopped once it has taken in every sample sent. One lost on the way (best effort) only makes this wait
  // run to its bound: the identification below is the check.
  test::wait_until([&] { return taken_in.load() >= imu_sent; }, kStreamTimeoutS);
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

// Component "excitation": inside the named flight phase each command gets exactly the scenario's
// excitation rate (excitation_rate_B) and thrust offset at t = stamp - phase start; outside it, and for
// fallback commands, commands pass unchanged; stamps are kept.
TEST(ExcitationNode, AddsTheExcitationInsideThePhaseOnly) {
  constexpr int kDomain = 107;
  const std::string exc = paths::data_file("scenarios/excitation.yaml");
  test::HostedProcess host("process: {name: exc, domain_id: 107}\ncomponents:\n  - {name: excitation, type: excitation,"
                           " config: {excitation_file: " + exc + ", phase: excitation, output_suffix: /excited}}\n");
  dds::ParticipantOptions o;
  o.domain_id = kDomain;
  o.name = "outer_loop_stand_in";
  dds::Participant p(o);
  constexpr std::uint64_t kStart = 10'000'000'000ull, kEnd = 40'000'000'000ull;
  constexpr std::uint64_t kProbeStamp = kStart + 3'200'000'001ull;  // inside the phase (excited), none of `in`
  const auto command_at = [](std::uint64_t stamp, std::uint32_t flags) {
    msg::RateThrustCommand c;
    c.header().stamp_ns(stamp);
    c.w_cmd_B({0.1, -0.2, 0.05});
    c.thrust_m_s2(9.81);
    c.status_flags(flags);
    return c;
  };
  std::mutex m;
  std::vector<msg::RateThrustCommand> got;
  std::atomic<bool> probe_excited{false};
  dds::Reader<msg::RateThrustCommand> excited(p, "rate_thrust_command", [&](const msg::RateThrustCommand& c, const dds::SampleInfo&) {
    if (c.header().stamp_ns() == kProbeStamp) {
      if (c.thrust_m_s2() != 9.81 || c.w_cmd_B()[0] != 0.1) probe_excited = true;
      return;
    }
    std::lock_guard<std::mutex> lock(m);
    got.push_back(c);
  }, dds::EndpointOptions{"/excited", ""});
  dds::Writer<msg::RateThrustCommand> commands(p, "rate_thrust_command");
  dds::Writer<msg::FlightPhase> phases(p, "flight_phase");
  ASSERT_TRUE(commands.wait_for_matched(1, 15.0));
  ASSERT_TRUE(phases.wait_for_matched(1, 15.0));
  ASSERT_TRUE(excited.wait_for_matched(1, 15.0));

  msg::FlightPhase other, phase;
  other.name("hover");
  other.start_ns(0);
  other.end_ns(kStart);
  phase.name("excitation");
  phase.start_ns(kStart);
  phase.end_ns(kEnd);
  phases.publish(other);
  phases.publish(phase);
  // flight_phase and the commands are different topics, ordered by nothing: the node has the phase once a
  // command inside it comes back excited. Probes carry a stamp of their own and are not in `got`.
  msg::RateThrustCommand probe = command_at(kProbeStamp, 0);
  ASSERT_TRUE(test::wait_until([&] { commands.publish(probe); return probe_excited.load(); }, kMatchTimeoutS))
      << "the excitation phase never reached the node";

  // Before the phase, at 3.2 s (roll chirp) and 12.5 s (pitch) into it, a fallback, and after it.
  const std::vector<std::pair<std::uint64_t, std::uint32_t>> in{
      {kStart - 1'000'000'000ull, 0}, {kStart + 3'200'000'000ull, 0}, {kStart + 12'500'000'000ull, 0},
      {kStart + 13'000'000'000ull, msg::CONTROL_FALLBACK}, {kEnd + 1'000'000ull, 0}};
  for (std::size_t i = 0; i < in.size(); ++i) {  // one at a time: the answers come back in order
    msg::RateThrustCommand c = command_at(in[i].first, in[i].second);
    commands.publish(c);
    ASSERT_TRUE(test::wait_until([&] { std::lock_guard<std::mutex> lock(m); return got.size() > i; }, kStreamTimeoutS))
        << "no answer to command " << i;
  }
  std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(got.size(), in.size());
  const sysid::ExcitationScenario scenario = sysid::load_excitation_file(exc);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const msg::RateThrustCommand& c = got[i];
    ASSERT_EQ(c.header().stamp_ns(), in[i].first);
    const bool inside = i == 1 || i == 2;
    const double t = static_cast<double>(in[i].first - kStart) * 1e-9;
    const Eigen::Vector3d w = inside ? sysid::excitation_rate_B(scenario, t) : Eigen::Vector3d::Zero();
    const double dT = inside ? sysid::excitation_thrust_offset(scenario, t) : 0.0;
    EXPECT_EQ(c.w_cmd_B()[0], 0.1 + w.x()) << i;
    EXPECT_EQ(c.w_cmd_B()[1], -0.2 + w.y()) << i;
    EXPECT_EQ(c.w_cmd_B()[2], 0.05 + w.z()) << i;
    EXPECT_EQ(c.thrust_m_s2(), 9.81 + dT) << i;
    if (inside) {
      EXPECT_GT(w.norm(), 0.5) << "the chosen times must be excited, or the check cannot fail";
    }
  }
}
}  // namespace
}  // namespace mavstack
