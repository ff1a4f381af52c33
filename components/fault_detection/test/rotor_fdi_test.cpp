// Rotor FDI against the real plant model: every rotor of three layouts is isolated when it loses its
// thrust or its motor stops, and nothing is declared in noisy, gusty or manoeuvring hover.
#include "mavstack/fault_detection/rotor_fdi.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/sim/plant.hpp"
#include "mavstack/sim/sensor_models.hpp"
#include "allocation_counter.hpp"

namespace mavstack::fault_detection {
namespace {

constexpr std::uint64_t kMs = 1000000;                // ns
constexpr std::uint64_t kFaultTimeNs = 500 * kMs;     // first fault, as in the issue
constexpr std::uint64_t kSecondFaultNs = 1000 * kMs;  // octocopter: the second, 0.5 s later
constexpr std::uint64_t kMaxDetectionDelayNs = 100 * kMs;
constexpr double kNominalDurationS = 20.0;

// A vehicle from deploy/vehicles, optionally with another built-in layout.
struct TestVehicle {
  std::string label;
  allocation::AllocationSetup setup;
};

TestVehicle load_vehicle(const std::string& file, const std::string& geometry = "") {
  allocation::GeometryRegistry registry;
  allocation::register_builtin_geometries(registry);
  const std::string path = paths::data_file("vehicles/" + file);
  TestVehicle v{file, allocation::load_allocation_file(path, &registry)};
  if (!geometry.empty()) {
    // There is no hexa_plus vehicle file: the FireFly with its rotors on the plus layout.
    const config::ConfigNode root = config::ConfigNode::load_file(path);
    v.setup.vehicle.geometry = geometry;
    v.setup.geometry = registry.create({v.setup.vehicle, root.child("allocation")});
    v.label = file + " as " + geometry;
  }
  v.label += " (" + std::string(v.setup.geometry->name()) + ")";
  return v;
}

const TestVehicle& hexa_x() {
  static const TestVehicle v = load_vehicle("firefly.yaml");
  return v;
}
const TestVehicle& hexa_plus() {
  static const TestVehicle v = load_vehicle("firefly.yaml", "hexa_plus");
  return v;
}
const TestVehicle& octo_x() {
  static const TestVehicle v = load_vehicle("octo_x.yaml");
  return v;
}

// The plant's rotors from the same geometry object the allocator uses (as the sim node does).
sim::PlantModel plant_model(const allocation::AllocationSetup& setup, const Eigen::Vector3d& centre_of_mass_B) {
  std::vector<vehicle::RotorDescription> rotors;
  for (const allocation::Rotor& r : setup.geometry->rotors()) {
    rotors.push_back({r.position_l * setup.vehicle.arm_length_m - centre_of_mass_B, r.spin,
                      setup.vehicle.rotor_moment_constant * r.moment_factor});
  }
  return sim::make_plant_model(setup.vehicle, rotors);
}

// Default sim config (sensor noise, drag, no wind), starting 100 m up.
sim::SimConfig default_sim() {
  sim::SimConfig c;
  c.initial_position_W = Eigen::Vector3d(0.0, 0.0, 100.0);
  return c;
}

// Attitude references and a thrust offset, tracked by a simple loop (see Rig::control).
struct Reference {
  double roll{0.0}, pitch{0.0}, yaw{0.0};  // rad
  double thrust_offset{0.0};               // m/s^2 added to the vertical-speed loop
};

// The plant, the allocator and the FDI wired as the stack would: the command for (t, t + 1 ms]
// is stamped t; the plant's samples at t + 1 ms follow.
class Rig {
 public:
  // `centre_of_mass_B`: where the plant's centre of mass really is (m, B); the FDI assumes 0.
  Rig(const TestVehicle& vehicle, const sim::SimConfig& config, const RotorFdiConfig& fdi_config = RotorFdiConfig(),
      const Eigen::Vector3d& centre_of_mass_B = Eigen::Vector3d::Zero())
      : allocator_(allocation::make_allocator(vehicle.setup)),
        fdi_(allocator_, vehicle.setup.vehicle, fdi_config),
        plant_(plant_model(vehicle.setup, centre_of_mass_B), config),
        tau_down_s_(vehicle.setup.vehicle.motor_time_constant_down_s),
        unit_rad_s_(vehicle.setup.vehicle.rotor_speed_unit_rad_s) {
    const double g = vehicle.setup.vehicle.gravity_m_s2;
    hover_ = allocator_.allocate(Eigen::Vector4d(0.0, 0.0, 0.0, g)).rotor_speeds_rad_s;
    gravity_ = g;
    sim::PlantState s;
    s.body.p_W = config.initial_position_W;
    s.rotor_speed_rad_s = hover_;
    s.landed = false;
    plant_.set_state(s);
    command_ = hover_;
    plant_.sample_initial(&out_);
    consume();
  }

  // The motor of `rotor` stops at `at_ns`: its measured speed decays to 0 with tau_down while the
  // command stays (the plant cannot do that yet; its thrust is removed by a rotor_loss fault).
  void stop_motor_at(int rotor, std::uint64_t at_ns) {
    stopped_rotor_ = rotor;
    stop_ns_ = at_ns;
  }

  // One millisecond, open loop at `command` or closed loop on `reference`.
  void step_open_loop() { step(); }
  void step_closed_loop(const Reference& reference) {
    command_ = allocator_.allocate(control(reference)).rotor_speeds_rad_s;
    step();
  }

  // Samples stamped in [from, to) never reach the FDI (a lossy link).
  void drop_imu(std::uint64_t from_ns, std::uint64_t to_ns) { drop_imu_ = {from_ns, to_ns}; }
  void drop_speeds(std::uint64_t from_ns, std::uint64_t to_ns) { drop_speeds_ = {from_ns, to_ns}; }

  std::uint64_t time_ns() const { return plant_.time_ns(); }
  const RotorFdi& fdi() const { return fdi_; }
  RotorFdi& fdi() { return fdi_; }
  const sim::GroundTruth& truth() const { return truth_; }
  const RotorVector& hover() const { return hover_; }
  const RotorVector& command() const { return command_; }

  std::uint64_t fdi_allocations() const { return fdi_allocations_; }

 private:
  void step() {
    const std::uint64_t before = test::allocation_count();
    fdi_.on_rotor_command({plant_.time_ns(), command_});
    fdi_allocations_ += test::allocation_count() - before;
    sim::RotorCommand c;
    c.armed = true;
    c.speed_rad_s = command_;
    plant_.step(kMs, c, &out_);
    consume();
  }

  void consume() {
    for (const sim::RotorSpeedMeasurement& m : out_.rotor_speeds) {
      RotorVector n = m.speed_rad_s;
      if (stopped_rotor_ >= 0 && m.stamp_ns >= stop_ns_) {
        const double decay = std::exp(-static_cast<double>(m.stamp_ns - stop_ns_) * 1e-9 / tau_down_s_);
        const double n0 = hover_(stopped_rotor_);
        n(stopped_rotor_) = sim::quantize_rotor_speed(n0 * decay, unit_rad_s_) * unit_rad_s_;  // eq. 19
      }
      const std::uint64_t before = test::allocation_count();
      if (m.stamp_ns < drop_speeds_.first || m.stamp_ns >= drop_speeds_.second) fdi_.on_rotor_speeds({m.stamp_ns, n});
      fdi_allocations_ += test::allocation_count() - before;
    }
    for (const sim::ImuSample& s : out_.imu) {
      const std::uint64_t before = test::allocation_count();
      if (s.stamp_ns < drop_imu_.first || s.stamp_ns >= drop_imu_.second) fdi_.on_imu({s.stamp_ns, s.w_B, s.f_B});
      fdi_allocations_ += test::allocation_count() - before;
      gyro_B_ = s.w_B;
    }
    if (!out_.ground_truth.empty()) truth_ = out_.ground_truth.back();
  }

  // Attitude (P on the rotation error) over a P rate loop on the noisy gyro (Sec. III-C), vertical
  // speed held at 0: enough to keep a 20 s manoeuvre sequence near hover.
  Eigen::Vector4d control(const Reference& ref) const {
    const Eigen::Matrix3d R = truth_.q_WB.toRotationMatrix();
    const Eigen::Matrix3d R_ref = (Eigen::AngleAxisd(ref.yaw, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(ref.pitch, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(ref.roll, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
    const Eigen::Matrix3d E = 0.5 * (R_ref.transpose() * R - R.transpose() * R_ref);
    const Eigen::Vector3d e_R(E(2, 1), E(0, 2), E(1, 0));
    const Eigen::Vector3d k_att(6.0, 6.0, 2.0), k_w(20.0, 20.0, 8.0);  // 1/s
    const Eigen::Vector3d w_ref = -k_att.cwiseProduct(e_R);
    Eigen::Vector4d u;
    u.head<3>() = k_w.cwiseProduct(w_ref - gyro_B_);
    const double vertical = gravity_ + 2.0 * (0.0 - truth_.v_W.z()) + ref.thrust_offset;
    u(3) = vertical / std::max(R(2, 2), 0.5);
    return u;
  }

  allocation::Allocator allocator_;
  RotorFdi fdi_;
  sim::Plant plant_;
  sim::StepOutputs out_;
  double tau_down_s_, unit_rad_s_, gravity_{9.81};
  RotorVector hover_, command_;
  sim::GroundTruth truth_{};
  Eigen::Vector3d gyro_B_{Eigen::Vector3d::Zero()};
  int stopped_rotor_{-1};
  std::uint64_t stop_ns_{0};
  std::pair<std::uint64_t, std::uint64_t> drop_imu_{0, 0}, drop_speeds_{0, 0};
  std::uint64_t fdi_allocations_{0};
};

const char* kind_name(FaultKind k) { return k == FaultKind::kMotorStopped ? "motor stopped" : "thrust lost"; }

struct Fault {
  int rotor;
  std::uint64_t at_ns;
};

// Runs open-loop hover with the faults and asserts each is isolated, in order, within 100 ms, with
// the expected kind, and that no other rotor is named.
void expect_isolated(const TestVehicle& vehicle, const std::vector<Fault>& faults, FaultKind kind,
                     bool closed_loop = false) {
  sim::SimConfig config = default_sim();
  for (const Fault& f : faults) config.faults.rotor_losses.push_back({f.at_ns * 1e-9, f.rotor, 0.0});
  Rig rig(vehicle, config);
  if (kind == FaultKind::kMotorStopped) {
    ASSERT_EQ(faults.size(), 1u) << "the emulation stops one motor";
    rig.stop_motor_at(faults[0].rotor, faults[0].at_ns);
  }
  const std::uint64_t end_ns = faults.back().at_ns + kMaxDetectionDelayNs + 50 * kMs;
  while (rig.time_ns() < end_ns) {
    if (closed_loop) {
      rig.step_closed_loop(Reference());
    } else {
      rig.step_open_loop();
    }
  }

  const std::string what = vehicle.label + (closed_loop ? ", closed loop, " : ", ") + kind_name(kind) + ", rotor" +
                           (faults.size() > 1 ? "s " : " ") + std::to_string(faults[0].rotor + 1) +
                           (faults.size() > 1 ? " then " + std::to_string(faults[1].rotor + 1) : "");
  const std::vector<Detection>& d = rig.fdi().detections();
  ASSERT_EQ(d.size(), faults.size()) << what;
  for (std::size_t k = 0; k < faults.size(); ++k) {
    EXPECT_EQ(d[k].rotor_index, faults[k].rotor) << what;
    EXPECT_EQ(d[k].kind, kind) << what;
    EXPECT_GE(d[k].stamp_ns, faults[k].at_ns) << what;
    EXPECT_LE(d[k].stamp_ns, faults[k].at_ns + kMaxDetectionDelayNs) << what;
    // Thrust fraction 0 is phi = 1; a stopped motor's deficit is past the threshold.
    if (kind == FaultKind::kThrustLost) {
      EXPECT_NEAR(d[k].fraction, 1.0, 0.3) << what;
    } else {
      EXPECT_GT(d[k].fraction, RotorFdiConfig().stop_threshold) << what;
    }
    std::printf("[ detect   ] %s: rotor %d (%s) after %.1f ms, fraction %.2f\n", what.c_str(),
                d[k].rotor_index + 1, kind_name(d[k].kind),
                static_cast<double>(d[k].stamp_ns - faults[k].at_ns) * 1e-6, d[k].fraction);
  }
  for (int i = 0; i < rig.fdi().rotor_count(); ++i) {
    const bool expected = std::any_of(faults.begin(), faults.end(), [i](const Fault& f) { return f.rotor == i; });
    EXPECT_EQ(rig.fdi().failed_rotors()[static_cast<std::size_t>(i)], expected) << what << ", rotor " << i + 1;
  }
  EXPECT_EQ(rig.fdi().counters().stale_speeds, 0u) << what;
}

void expect_every_rotor_isolated(const TestVehicle& vehicle, FaultKind kind, bool closed_loop = false) {
  const int rotors = allocation::make_allocator(vehicle.setup).rotor_count();
  for (int i = 0; i < rotors; ++i) expect_isolated(vehicle, {{i, kFaultTimeNs}}, kind, closed_loop);
}

// A lost propeller (plant rotor_loss, thrust fraction 0, motor spinning) is isolated to its rotor.
TEST(RotorFdiThrustLoss, HexaXIsolatesEachRotorWithin100Ms) {
  expect_every_rotor_isolated(hexa_x(), FaultKind::kThrustLost);
}
TEST(RotorFdiThrustLoss, HexaPlusIsolatesEachRotorWithin100Ms) {
  expect_every_rotor_isolated(hexa_plus(), FaultKind::kThrustLost);
}
TEST(RotorFdiThrustLoss, OctoXIsolatesEachRotorWithin100Ms) {
  expect_every_rotor_isolated(octo_x(), FaultKind::kThrustLost);
}

// The same with the attitude loop flying (it speeds the other rotors up against the loss).
TEST(RotorFdiThrustLoss, ClosedLoopIsolatesEachRotorWithin100Ms) {
  expect_every_rotor_isolated(hexa_x(), FaultKind::kThrustLost, true);
  expect_every_rotor_isolated(hexa_plus(), FaultKind::kThrustLost, true);
  expect_every_rotor_isolated(octo_x(), FaultKind::kThrustLost, true);
}

// phi estimates the lost fraction: 1 - thrust_fraction. Above the threshold the rotor is declared,
// below it never, however long it lasts.
TEST(RotorFdiThrustLoss, EstimatedFractionMatchesPartialLoss) {
  const double threshold = RotorFdiConfig().loss_threshold;
  for (const double remaining : {0.0, 0.2, 0.4, 0.6, 0.8}) {
    const double lost = 1.0 - remaining;
    sim::SimConfig config = default_sim();
    config.faults.rotor_losses.push_back({kFaultTimeNs * 1e-9, 1, remaining});
    Rig rig(hexa_x(), config);
    double phi_sum = 0.0;
    int phi_samples = 0;
    while (rig.time_ns() < kFaultTimeNs + 300 * kMs) {
      rig.step_open_loop();
      // After the filter has settled on the step, before a declaration removes the rotor.
      if (rig.time_ns() >= kFaultTimeNs + 20 * kMs && !rig.fdi().failed_rotors()[1]) {
        phi_sum += rig.fdi().loss_monitor().phi(1);
        ++phi_samples;
      }
    }
    ASSERT_GT(phi_samples, 0) << "remaining " << remaining;
    EXPECT_NEAR(phi_sum / phi_samples, lost, 0.1) << "remaining " << remaining;
    const std::vector<Detection>& d = rig.fdi().detections();
    if (lost > threshold + 0.05) {
      ASSERT_EQ(d.size(), 1u) << "remaining " << remaining;
      EXPECT_EQ(d[0].rotor_index, 1);
      EXPECT_NEAR(d[0].fraction, lost, 0.1) << "remaining " << remaining;
    } else if (lost < threshold - 0.05) {
      EXPECT_TRUE(d.empty()) << "remaining " << remaining;
    }
  }
}

// A stopped motor (speed decaying with tau_down under a held command) is isolated as such.
TEST(RotorFdiMotorStop, HexaXIsolatesEachRotorWithin100Ms) {
  expect_every_rotor_isolated(hexa_x(), FaultKind::kMotorStopped);
}
TEST(RotorFdiMotorStop, HexaPlusIsolatesEachRotorWithin100Ms) {
  expect_every_rotor_isolated(hexa_plus(), FaultKind::kMotorStopped);
}
TEST(RotorFdiMotorStop, OctoXIsolatesEachRotorWithin100Ms) {
  expect_every_rotor_isolated(octo_x(), FaultKind::kMotorStopped);
}

// Two propellers lost 0.5 s apart (the vehicle tumbling open loop after the first): both isolated,
// for every pair distance on the octocopter's ring (neighbour to opposite) and both spin pairings.
TEST(RotorFdiThrustLoss, OctoXIsolatesTwoRotorsInTurn) {
  for (int first = 0; first < 2; ++first) {
    for (int distance = 1; distance <= 4; ++distance) {
      expect_isolated(octo_x(), {{first, kFaultTimeNs}, {(first + distance) % 8, kSecondFaultNs}},
                      FaultKind::kThrustLost);
    }
  }
}

// What a nominal flight does to the monitors: nothing declared, and the margin printed.
struct Nominal {
  NominalStatistics statistics;
  double max_speed_change_rad_s;  // largest |n_cmd - n_hover| flown
  Eigen::Vector3d max_attitude;   // largest |roll|, |pitch|, |yaw| flown (rad)
  std::size_t detections;
  std::uint64_t stale_speeds, imu_samples;
};

Nominal run_nominal(const TestVehicle& vehicle, const sim::SimConfig& config, bool manoeuvres,
                    const RotorFdiConfig& fdi_config, const Eigen::Vector3d& centre_of_mass_B) {
  Rig rig(vehicle, config, fdi_config, centre_of_mass_B);
  Nominal n{NominalStatistics(), 0.0, Eigen::Vector3d::Zero(), 0, 0, 0};
  const std::uint64_t end_ns = static_cast<std::uint64_t>(kNominalDurationS * 1e9);
  while (rig.time_ns() < end_ns) {
    Reference ref;
    if (manoeuvres) {
      // 0.5 s steps cycling through thrust up/down, roll, pitch, yaw and a combined tilt.
      const int phase = static_cast<int>(rig.time_ns() / (500 * kMs)) % 10;
      switch (phase) {
        case 1: ref.thrust_offset = 3.0; break;
        case 2: ref.thrust_offset = -3.0; break;
        case 3: ref.roll = 0.35; break;
        case 4: ref.roll = -0.35; break;
        case 5: ref.pitch = 0.35; break;
        case 6: ref.pitch = -0.35; break;
        case 7: ref.yaw = 0.6; break;
        case 8: ref.roll = 0.25; ref.pitch = -0.25; ref.yaw = -0.3; break;
        default: break;
      }
    }
    rig.step_closed_loop(ref);
    n.max_speed_change_rad_s = std::max(n.max_speed_change_rad_s, (rig.command() - rig.hover()).cwiseAbs().maxCoeff());
    const Eigen::Matrix3d R = rig.truth().q_WB.toRotationMatrix();
    n.max_attitude = n.max_attitude.cwiseMax(
        Eigen::Vector3d(std::abs(std::atan2(R(2, 1), R(2, 2))), std::abs(std::asin(std::clamp(-R(2, 0), -1.0, 1.0))),
                        std::abs(std::atan2(R(1, 0), R(0, 0)))));
  }
  n.statistics = rig.fdi().nominal();
  n.detections = rig.fdi().detections().size();
  n.stale_speeds = rig.fdi().counters().stale_speeds;
  n.imu_samples = rig.fdi().counters().imu.accepted;
  if (n.detections > 0) {
    const Detection& d = rig.fdi().detections().front();
    std::printf("[ detected ] rotor %d (%s) at %.3f s\n", d.rotor_index + 1, kind_name(d.kind), d.stamp_ns * 1e-9);
  }
  return n;
}

Nominal fly_nominal(const TestVehicle& vehicle, const sim::SimConfig& config, bool manoeuvres,
                    const std::string& what, const RotorFdiConfig& fdi_config = RotorFdiConfig(),
                    const Eigen::Vector3d& centre_of_mass_B = Eigen::Vector3d::Zero()) {
  const Nominal n = run_nominal(vehicle, config, manoeuvres, fdi_config, centre_of_mass_B);
  EXPECT_EQ(n.detections, 0u) << what;
  EXPECT_EQ(n.stale_speeds, 0u) << what;
  EXPECT_GE(n.imu_samples, static_cast<std::uint64_t>(kNominalDurationS * 1000.0) - 1) << what;
  const RotorFdiConfig& c = fdi_config;
  std::printf("[ margin   ] %s: max phi %.3f (rotor %d at %.3f s), margin %.1f; max deficit %.3f, margin %.1f\n",
              what.c_str(), n.statistics.max_loss_fraction, n.statistics.max_loss_rotor + 1,
              n.statistics.max_loss_stamp_ns * 1e-9, c.loss_threshold / n.statistics.max_loss_fraction,
              n.statistics.max_speed_deficit, c.stop_threshold / n.statistics.max_speed_deficit);
  // Both statistics must stay clearly below their thresholds, not just under them.
  EXPECT_LT(n.statistics.max_loss_fraction, 0.5 * c.loss_threshold) << what;
  EXPECT_LT(n.statistics.max_speed_deficit, 0.5 * c.stop_threshold) << what;
  return n;
}

const TestVehicle& vehicle_by_index(int v) { return v == 0 ? hexa_x() : v == 1 ? hexa_plus() : octo_x(); }

// 20 s of closed-loop hover with the default sensor noise (the loop flies the noisy gyro).
TEST(RotorFdiNominal, NoDetectionInNoisyHover) {
  for (int v = 0; v < 3; ++v) fly_nominal(vehicle_by_index(v), default_sim(), false, vehicle_by_index(v).label + ", hover");
}

// 20 s in 2 m/s mean wind with Dryden gusts.
TEST(RotorFdiNominal, NoDetectionInGusts) {
  sim::SimConfig config = default_sim();
  config.wind.mean_W = Eigen::Vector3d(2.0, 0.0, 0.0);
  config.wind.gusts.enabled = true;
  for (int v = 0; v < 3; ++v) fly_nominal(vehicle_by_index(v), config, false, vehicle_by_index(v).label + ", gusts");
}

// 20 s of thrust, roll, pitch and yaw steps: the rotor speeds step with the motor lag.
TEST(RotorFdiNominal, NoDetectionUnderStepCommands) {
  for (int v = 0; v < 3; ++v) {
    const Nominal n = fly_nominal(vehicle_by_index(v), default_sim(), true, vehicle_by_index(v).label + ", steps");
    // The sequence really moved the motors and the attitude.
    EXPECT_GT(n.max_speed_change_rad_s, 100.0) << vehicle_by_index(v).label;
    EXPECT_GT(n.max_attitude.x(), 0.25) << vehicle_by_index(v).label;
    EXPECT_GT(n.max_attitude.y(), 0.25) << vehicle_by_index(v).label;
    EXPECT_GT(n.max_attitude.z(), 0.2) << vehicle_by_index(v).label;
  }
}

// A centre of mass 1-2 cm off the rotor plane's centre (the FDI assumes 0) makes the rotors trim a
// torque that Eq. 18 reads as a missing rotor: without the bias tracking it eats the margin (at 2 cm
// a false detection), with it the step sequence keeps its margin.
TEST(RotorFdiNominal, BiasTrackingAbsorbsCentreOfMassOffset) {
  RotorFdiConfig tracking;
  tracking.bias_time_constant_s = 2.0;
  for (const double offset_m : {0.01, 0.02}) {
    const Eigen::Vector3d com_B(offset_m, offset_m, 0.0);
    const std::string what = "firefly.yaml, steps, centre of mass +" + std::to_string(offset_m) + " m in x and y";
    const Nominal off = run_nominal(hexa_x(), default_sim(), true, RotorFdiConfig(), com_B);
    const Nominal on = fly_nominal(hexa_x(), default_sim(), true, what + ", bias tracked", tracking, com_B);
    std::printf("[ margin   ] %s, bias not tracked: max phi %.3f, %zu detections\n", what.c_str(),
                off.statistics.max_loss_fraction, off.detections);
    EXPECT_GT(off.statistics.max_loss_fraction, 2.0 * on.statistics.max_loss_fraction) << what;
  }
}

// Bad samples of every kind are ignored and counted; neither the monitors nor a latched failure
// suffer: the rotor lost afterwards is still isolated in time, and the failure stays latched.
TEST(RotorFdiBadInput, IsCountedAndIgnored) {
  sim::SimConfig config = default_sim();
  config.faults.rotor_losses.push_back({kFaultTimeNs * 1e-9, 2, 0.0});
  Rig rig(hexa_x(), config);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const int n = rig.fdi().rotor_count();
  auto feed_garbage = [&](RotorFdi& fdi) {
    const std::uint64_t t = rig.time_ns();
    const RotorVector hover = rig.hover();
    RotorVector with_nan = hover;
    with_nan(1) = nan;
    RotorVector with_inf = hover;
    with_inf(0) = -inf;
    EXPECT_FALSE(fdi.on_imu({t + 1, Eigen::Vector3d(nan, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 9.81)}));
    EXPECT_FALSE(fdi.on_imu({t + 1, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, inf, 9.81)}));
    EXPECT_FALSE(fdi.on_imu({t, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 9.81)}));       // repeated
    EXPECT_FALSE(fdi.on_imu({t - kMs, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 9.81)}));  // backwards
    EXPECT_FALSE(fdi.on_rotor_speeds({t + 1, with_nan}));
    EXPECT_FALSE(fdi.on_rotor_speeds({t + 1, RotorVector::Constant(n - 2, 500.0)}));
    EXPECT_FALSE(fdi.on_rotor_speeds({t + 1, RotorVector::Constant(kMaxRotors, 500.0)}));
    EXPECT_FALSE(fdi.on_rotor_speeds({t + 1, RotorVector()}));
    EXPECT_FALSE(fdi.on_rotor_speeds({t - kMs, RotorVector::Zero(n)}));  // backwards: a stopped motor
    EXPECT_FALSE(fdi.on_rotor_command({t - 2 * kMs, RotorVector::Zero(n)}));
    EXPECT_FALSE(fdi.on_rotor_command({t + 1, with_inf}));
    EXPECT_FALSE(fdi.on_rotor_command({t + 1, RotorVector::Constant(n + 1, 500.0)}));
  };
  while (rig.time_ns() < 300 * kMs) rig.step_open_loop();
  const RotorFdiCounters before = rig.fdi().counters();
  feed_garbage(rig.fdi());
  const RotorFdiCounters c = rig.fdi().counters();
  EXPECT_EQ(c.imu.non_finite - before.imu.non_finite, 2u);
  EXPECT_EQ(c.imu.duplicate - before.imu.duplicate, 1u);
  EXPECT_EQ(c.imu.reordered - before.imu.reordered, 1u);
  EXPECT_EQ(c.speeds.non_finite - before.speeds.non_finite, 1u);
  EXPECT_EQ(c.speeds.bad_size - before.speeds.bad_size, 3u);
  EXPECT_EQ(c.speeds.reordered - before.speeds.reordered, 1u);
  EXPECT_EQ(c.command.non_finite - before.command.non_finite, 1u);
  EXPECT_EQ(c.command.bad_size - before.command.bad_size, 1u);
  EXPECT_EQ(c.command.reordered - before.command.reordered, 1u);
  EXPECT_EQ(c.imu.accepted, before.imu.accepted);
  EXPECT_EQ(c.speeds.accepted, before.speeds.accepted);
  EXPECT_EQ(c.command.accepted, before.command.accepted);
  // One far-future stamp per stream must not blind it: rejected, and the next samples go on.
  const std::uint64_t future = rig.time_ns() + 3600ULL * 1000 * kMs;
  EXPECT_FALSE(rig.fdi().on_imu({future, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 9.81)}));
  EXPECT_FALSE(rig.fdi().on_rotor_speeds({future, rig.hover()}));
  EXPECT_FALSE(rig.fdi().on_rotor_command({future, rig.hover()}));
  const RotorFdiCounters after = rig.fdi().counters();
  EXPECT_EQ(after.imu.future + after.speeds.future + after.command.future, 3u);

  while (rig.time_ns() < kFaultTimeNs + 150 * kMs) rig.step_open_loop();
  ASSERT_EQ(rig.fdi().detections().size(), 1u);
  EXPECT_EQ(rig.fdi().detections()[0].rotor_index, 2);
  EXPECT_LE(rig.fdi().detections()[0].stamp_ns, kFaultTimeNs + kMaxDetectionDelayNs);
  const std::vector<bool> failed = rig.fdi().failed_rotors();
  feed_garbage(rig.fdi());
  EXPECT_EQ(rig.fdi().failed_rotors(), failed);
  EXPECT_EQ(rig.fdi().detections().size(), 1u);
}

// A lost IMU stretch restarts the filters (counted) and an absent speed stream pauses the thrust
// monitor (counted), without a false detection; the loss that follows is still isolated in time.
TEST(RotorFdiBadInput, GapsRestartTheMonitorWithoutFalseDetection) {
  sim::SimConfig config = default_sim();
  config.faults.rotor_losses.push_back({kFaultTimeNs * 1e-9, 4, 0.0});
  Rig rig(hexa_x(), config);
  rig.drop_imu(200 * kMs, 220 * kMs);
  while (rig.time_ns() < 300 * kMs) rig.step_open_loop();
  rig.drop_speeds(300 * kMs, 340 * kMs);
  while (rig.time_ns() < kFaultTimeNs + 150 * kMs) rig.step_open_loop();
  const RotorFdiCounters c = rig.fdi().counters();
  EXPECT_EQ(c.imu_gaps, 1u);
  // Stale from the speeds_timeout after the last sample to the first new one.
  const double timeout_ms = RotorFdiConfig().speeds_timeout_s * 1e3;
  EXPECT_NEAR(static_cast<double>(c.stale_speeds), 40.0 - timeout_ms, 1.0);
  ASSERT_EQ(rig.fdi().detections().size(), 1u);
  EXPECT_EQ(rig.fdi().detections()[0].rotor_index, 4);
  EXPECT_GE(rig.fdi().detections()[0].stamp_ns, kFaultTimeNs);
  EXPECT_LE(rig.fdi().detections()[0].stamp_ns, kFaultTimeNs + kMaxDetectionDelayNs);
}

// reset() forgets the failure; the monitors run on and find the (still missing) rotor again.
TEST(RotorFdiReset, ForgetsFailuresAndFindsThemAgain) {
  sim::SimConfig config = default_sim();
  config.faults.rotor_losses.push_back({kFaultTimeNs * 1e-9, 0, 0.0});
  Rig rig(hexa_x(), config);
  while (rig.time_ns() < kFaultTimeNs + 150 * kMs) rig.step_open_loop();
  ASSERT_EQ(rig.fdi().detections().size(), 1u);
  rig.fdi().reset();
  EXPECT_TRUE(rig.fdi().detections().empty());
  EXPECT_EQ(rig.fdi().failed_rotors(), std::vector<bool>(6, false));
  const std::uint64_t reset_ns = rig.time_ns();
  while (rig.time_ns() < reset_ns + 300 * kMs) rig.step_open_loop();
  ASSERT_EQ(rig.fdi().detections().size(), 1u);
  EXPECT_EQ(rig.fdi().detections()[0].rotor_index, 0);
  // Restarted filters settle first, then the persistence runs.
  const RotorFdiConfig c;
  EXPECT_GE(rig.fdi().detections()[0].stamp_ns,
            reset_ns + static_cast<std::uint64_t>((c.settle_time_s + c.loss_persistence_s) * 1e9));
}

// The sample path, declarations of both kinds included, never allocates (its Eigen types have
// fixed maximum sizes and so never reach the heap; the counter sees the std containers); a propeller and a motor
// lost 50 ms apart are both isolated with their kinds.
TEST(RotorFdiSamplePath, AllocatesNothing) {
  if (!test::counting_allocations()) GTEST_SKIP() << "a sanitizer build: operator new is the sanitizer's";
  sim::SimConfig config = default_sim();
  config.faults.rotor_losses.push_back({kFaultTimeNs * 1e-9, 0, 0.0});
  config.faults.rotor_losses.push_back({(kFaultTimeNs + 50 * kMs) * 1e-9, 3, 0.0});
  Rig rig(hexa_x(), config);
  rig.stop_motor_at(3, kFaultTimeNs + 50 * kMs);
  while (rig.time_ns() < kFaultTimeNs + 200 * kMs) rig.step_open_loop();
  EXPECT_EQ(rig.fdi_allocations(), 0u);
  ASSERT_EQ(rig.fdi().detections().size(), 2u);
  EXPECT_EQ(rig.fdi().detections()[0].rotor_index, 0);
  EXPECT_EQ(rig.fdi().detections()[0].kind, FaultKind::kThrustLost);
  EXPECT_EQ(rig.fdi().detections()[1].rotor_index, 3);
  EXPECT_EQ(rig.fdi().detections()[1].kind, FaultKind::kMotorStopped);
  EXPECT_GT(test::allocation_count(), 0u) << "the counter counts";
}

// A config value out of range is a construction error naming the key.
TEST(RotorFdiConfig, OutOfRangeValuesAreRejected) {
  const allocation::Allocator allocator = allocation::make_allocator(hexa_x().setup);
  const vehicle::VehicleDescription& v = hexa_x().setup.vehicle;
  auto rejects = [&](auto edit, const std::string& key) {
    RotorFdiConfig c;
    edit(c);
    try {
      RotorFdi fdi(allocator, v, c);
      ADD_FAILURE() << key << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  rejects([](RotorFdiConfig& c) { c.loss_threshold = 0.0; }, "loss_threshold");
  rejects([](RotorFdiConfig& c) { c.filter_cutoff_hz = 500.0; }, "filter_cutoff_hz");
  rejects([](RotorFdiConfig& c) { c.gyro_noise_density = std::nan(""); }, "gyro_noise_density");
  rejects([](RotorFdiConfig& c) { c.stop_threshold = 1.0; }, "stop_threshold");
  rejects([](RotorFdiConfig& c) { c.max_imu_gap_s = 0.0005; }, "max_imu_gap_s");
  rejects([](RotorFdiConfig& c) { c.min_signature_sigma = -1.0; }, "min_signature_sigma");
  EXPECT_NO_THROW(RotorFdi(allocator, v, RotorFdiConfig()));
}

}  // namespace
}  // namespace mavstack::fault_detection
