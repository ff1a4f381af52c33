// Scheduled faults take effect at their time; invalid input takes the documented fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "mavstack/sim/plant.hpp"
#include "test_vehicle.hpp"

namespace mavstack::sim {
namespace {

using test::kMs;

// Losing rotor 0 at 1 s in hover: before, nothing moves; from 1 s the thrust is 5/6 of the weight
// (a_z = -g/6 at once, level and at rest) and the lost arm's torque is missing.
TEST(PlantFaults, RotorLossTakesEffectAtScheduledTime) {
  const PlantModel model = test::firefly_model();
  const double n_h = test::hover_speed(model);
  SimConfig config = test::quiet_config();
  config.faults.rotor_losses.push_back({1.0, 0, 0.0});
  Plant plant(model, config);
  plant.set_state(test::airborne_state(Eigen::Vector3d(0.0, 0.0, 10.0), n_h));
  StepOutputs out;
  bool seen = false;
  for (int k = 1; k <= 1100; ++k) {
    plant.step(kMs, test::uniform_command(n_h), &out);
    ASSERT_EQ(out.ground_truth.size(), 1u);
    const GroundTruth& g = out.ground_truth[0];
    if (g.stamp_ns < 1000 * kMs) {
      EXPECT_TRUE(out.faults.empty());
      EXPECT_EQ(g.thrust_fraction[0], 1.0);
      EXPECT_NEAR(g.a_W.norm(), 0.0, 1e-9) << k;
    } else if (g.stamp_ns == 1000 * kMs) {
      ASSERT_EQ(out.faults.size(), 1u);
      EXPECT_EQ(out.faults[0].kind, FaultEvent::Kind::kRotorLoss);
      EXPECT_EQ(out.faults[0].stamp_ns, 1000 * kMs);
      EXPECT_EQ(out.faults[0].rotor_index, 0);
      EXPECT_EQ(g.thrust_fraction[0], 0.0);
      EXPECT_NEAR(g.a_W.z(), -model.gravity_m_s2 / 6.0, 1e-9);
      seen = true;
    }
  }
  EXPECT_TRUE(seen);
  // Rotor 0 sits at +30 deg (x > 0, y > 0): without it the body rolls positive-y-side down
  // (w_x < 0) and pitches nose down (w_y > 0), and loses its spin +1 reaction (yaw rate > 0).
  const Eigen::Vector3d w = plant.state().body.w_B;
  EXPECT_LT(w.x(), -0.1);
  EXPECT_GT(w.y(), 0.1);
  EXPECT_GT(w.z(), 0.0);
}

// A motor stopping at 1 s in hover: from then on it ignores its commands and spins down as the motor lag
// says, n(t) = n_h exp(-(t - 1) / tau_down) (the RK4 substeps integrate the lag exactly at the substep
// grid); the other rotors keep following the command, and the event is reported once.
TEST(PlantFaults, MotorStopSpinsTheRotorDownWithTheMotorLag) {
  const PlantModel model = test::firefly_model();
  const double n_h = test::hover_speed(model);
  SimConfig config = test::quiet_config();
  config.faults.motor_stops.push_back({1.0, 2});
  Plant plant(model, config);
  plant.set_state(test::airborne_state(Eigen::Vector3d(0.0, 0.0, 10.0), n_h));
  StepOutputs out;
  int events = 0;
  const double tau = model.motor_time_constant_down_s;
  for (int k = 1; k <= 1100; ++k) {
    plant.step(kMs, test::uniform_command(n_h + 50.0 * (k > 1050)), &out);  // a step up late: ignored by rotor 2
    for (const FaultEvent& f : out.faults) {
      events += f.kind == FaultEvent::Kind::kMotorStop && f.rotor_index == 2 && f.stamp_ns == 1000 * kMs;
    }
    const double t = static_cast<double>(k) * 1e-3;
    const double n2 = plant.state().rotor_speed_rad_s[2];
    if (t < 1.0) {
      EXPECT_NEAR(n2, n_h, 1e-9) << k;
    } else if (k <= 1050) {
      EXPECT_NEAR(n2, n_h * std::exp(-(t - 1.0) / tau), 1e-6 * n_h) << k;
      EXPECT_NEAR(plant.state().rotor_speed_rad_s[0], n_h, 1e-9) << k;
    }
  }
  EXPECT_EQ(events, 1);
  EXPECT_LT(plant.state().rotor_speed_rad_s[2], n_h * std::exp(-0.1 / tau) + 1e-6);
  EXPECT_GT(plant.state().rotor_speed_rad_s[0], n_h + 1.0);  // the others took the step
}

// A dropout over [2.0, 2.5) s suppresses the 10 poses valid then, with begin and end events.
TEST(PlantFaults, PoseDropoutSuppressesPosesInWindow) {
  const PlantModel model = test::firefly_model();
  SimConfig config = test::quiet_config();
  config.faults.pose_dropouts.push_back({2.0, 0.5});
  Plant plant(model, config);
  std::vector<std::uint64_t> stamps;
  std::vector<FaultEvent> events;
  StepOutputs out;
  for (int k = 0; k < 4000; ++k) {
    plant.step(kMs, test::uniform_command(0.0, false), &out);
    for (const PoseMeasurement& m : out.pose) {
      stamps.push_back(m.stamp_ns);
    }
    events.insert(events.end(), out.faults.begin(), out.faults.end());
  }
  for (const std::uint64_t t : stamps) {
    EXPECT_TRUE(t < 2000 * kMs || t >= 2500 * kMs) << t;
  }
  EXPECT_EQ(stamps.size(), 80u - 10u);  // 50 ms .. 4 s, less the window
  EXPECT_EQ(plant.status().pose_dropped, 10u);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, FaultEvent::Kind::kPoseDropoutBegin);
  EXPECT_EQ(events[0].stamp_ns, 2000 * kMs);
  EXPECT_EQ(events[1].kind, FaultEvent::Kind::kPoseDropoutEnd);
  EXPECT_EQ(events[1].stamp_ns, 2500 * kMs);
}

// A spike scheduled at 1.0005 s lands on the next IMU sample (1.001 s) only.
TEST(PlantFaults, ImuSpikeHitsOneSample) {
  const PlantModel model = test::firefly_model();
  SimConfig config = test::quiet_config();
  const Eigen::Vector3d spike_gyro(0.0, 8.0, 0.0), spike_accel(-50.0, 0.0, 0.0);
  config.faults.imu_spikes.push_back({1.0005, spike_gyro, spike_accel});
  Plant plant(model, config);
  StepOutputs out;
  const Eigen::Vector3d rest_f_B(0.0, 0.0, model.gravity_m_s2);
  for (int k = 0; k < 1100; ++k) {
    plant.step(kMs, test::uniform_command(0.0, false), &out);
    ASSERT_EQ(out.imu.size(), 1u);
    const ImuSample& s = out.imu[0];
    const bool hit = s.stamp_ns == 1001 * kMs;
    EXPECT_EQ(s.w_B, hit ? spike_gyro : Eigen::Vector3d::Zero()) << s.stamp_ns;
    EXPECT_EQ(s.f_B, hit ? Eigen::Vector3d(rest_f_B + spike_accel) : rest_f_B) << s.stamp_ns;
    EXPECT_EQ(out.faults.size(), hit ? 1u : 0u);
  }
  EXPECT_EQ(plant.status().imu_spikes, 1u);
}

// A fault on a rotor the vehicle does not have is a start-up error.
TEST(PlantFaults, RotorIndexOutOfRangeIsRejected) {
  SimConfig config;
  config.faults.rotor_losses.push_back({1.0, test::kHexaRotors, 0.0});
  EXPECT_THROW(Plant(test::firefly_model(), config), std::invalid_argument);
}

// A non-finite command entry keeps that rotor's previous target and is counted, never thrown.
TEST(PlantFaults, NonFiniteCommandKeepsPreviousTarget) {
  const PlantModel model = test::firefly_model();
  SimConfig config = test::quiet_config();
  config.initial_position_W = Eigen::Vector3d(0.0, 0.0, 100.0);
  Plant plant(model, config);
  StepOutputs out;
  plant.step(500 * kMs, test::uniform_command(400.0), &out);
  RotorCommand bad = test::uniform_command(600.0);
  bad.speed_rad_s[2] = std::nan("");
  plant.step(500 * kMs, bad, &out);
  EXPECT_NEAR(plant.state().rotor_speed_rad_s[2], 400.0, 1e-6);
  EXPECT_NEAR(plant.state().rotor_speed_rad_s[1], 600.0, 1e-6);
  EXPECT_EQ(plant.status().invalid_commands, 1u);
}

}  // namespace
}  // namespace mavstack::sim
