// Physics of the plant against analytic results: free fall, hover, torque-free rotation, motor
// lag, substep convergence, ground contact, drag.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "mavstack/sim/plant.hpp"
#include "test_vehicle.hpp"

namespace mavstack::sim {
namespace {

using test::kMs;

// Steps `plant` for `duration_ns` in 1 ms steps with `command`, calling `on_step` after each.
void run(Plant* plant, std::uint64_t duration_ns, const RotorCommand& command,
         const std::function<void(const StepOutputs&)>& on_step = {}) {
  StepOutputs outputs;
  for (std::uint64_t t = 0; t < duration_ns; t += kMs) {
    plant->step(kMs, command, &outputs);
    if (on_step) {
      on_step(outputs);
    }
  }
}

double seconds(std::uint64_t ns) { return static_cast<double>(ns) * 1e-9; }

// Rotors stopped, no drag: z(t) = z0 - g t^2 / 2 and the accelerometer reads 0 (free fall).
TEST(PlantPhysics, FreeFallMatchesGravity) {
  constexpr double kZ0 = 100.0;  // m: stays airborne for the 2 s
  const PlantModel model = test::firefly_model();
  SimConfig config = test::quiet_config();
  config.initial_position_W = Eigen::Vector3d(0.0, 0.0, kZ0);
  Plant plant(model, config);
  ASSERT_FALSE(plant.state().landed);
  int samples = 0;
  run(&plant, 2000 * kMs, test::uniform_command(0.0, false), [&](const StepOutputs& out) {
    for (const GroundTruth& g : out.ground_truth) {
      const double t = seconds(g.stamp_ns);
      // RK4 integrates a quadratic exactly: only rounding remains.
      EXPECT_NEAR(g.p_W.z(), kZ0 - 0.5 * model.gravity_m_s2 * t * t, 1e-9) << "t = " << t;
      EXPECT_NEAR(g.v_W.z(), -model.gravity_m_s2 * t, 1e-10) << "t = " << t;
      EXPECT_NEAR(g.a_W.z(), -model.gravity_m_s2, 1e-12);
      ++samples;
    }
    for (const ImuSample& s : out.imu) {
      EXPECT_LT(s.f_B.norm(), 1e-12);
    }
  });
  EXPECT_EQ(samples, 2000);
}

// All rotors at n_h = sqrt(m g / (N k_n)): thrust equals weight and, with alternating spins on a
// symmetric hexagon, torques cancel; only rounding drives drift (bound: 1 um, 1e-9 rad in 10 s).
TEST(PlantPhysics, HoverAtAnalyticSpeedStaysPut) {
  const PlantModel model = test::firefly_model();
  const double n_h = test::hover_speed(model);
  ASSERT_GT(n_h, model.rotor_speed_min_rad_s);
  ASSERT_LT(n_h, model.rotor_speed_max_rad_s);
  Plant plant(model, SimConfig{});  // default drag: zero at zero airspeed
  const Eigen::Vector3d p0(0.0, 0.0, 1.0);
  plant.set_state(test::airborne_state(p0, n_h));
  run(&plant, 10000 * kMs, test::uniform_command(n_h));
  EXPECT_LT((plant.state().body.p_W - p0).norm(), 1e-6);
  EXPECT_LT(plant.state().body.q_WB.angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
  EXPECT_FALSE(plant.state().landed);
}

// F = k_n n^2: at 1.1 n_h the thrust is 1.21 m g, so the vertical acceleration is 0.21 g.
TEST(PlantPhysics, ThrustGrowsWithSquaredSpeed) {
  const PlantModel model = test::firefly_model();
  const double n = 1.1 * test::hover_speed(model);
  Plant plant(model, test::quiet_config());
  plant.set_state(test::airborne_state(Eigen::Vector3d(0.0, 0.0, 1.0), n));
  EXPECT_NEAR(plant.acceleration_W().z(), (1.1 * 1.1 - 1.0) * model.gravity_m_s2, 1e-12);
}

// Rotors stopped in free fall: no external torque about the centre of mass, so the rotational
// kinetic energy w.I w / 2 and the angular momentum R I w in W are conserved while the body
// tumbles (rate close to the unstable intermediate axis).
TEST(PlantPhysics, TorqueFreeRotationConservesEnergyAndMomentum) {
  const PlantModel model = test::firefly_model();
  SimConfig config = test::quiet_config();
  config.initial_position_W = Eigen::Vector3d(0.0, 0.0, 1000.0);
  Plant plant(model, config);
  PlantState s = plant.state();
  s.body.w_B = Eigen::Vector3d(0.3, 4.0, 0.2);  // rad/s
  plant.set_state(s);
  const Eigen::Matrix3d& I = model.inertia_kgm2;
  const auto energy = [&I](const RigidBodyState& b) { return 0.5 * b.w_B.dot(I * b.w_B); };
  const auto momentum_W = [&I](const RigidBodyState& b) {
    return Eigen::Vector3d(b.q_WB * (I * b.w_B));
  };
  const double e0 = energy(plant.state().body);
  const Eigen::Vector3d l0 = momentum_W(plant.state().body);
  run(&plant, 10000 * kMs, test::uniform_command(0.0, false));
  const RigidBodyState& b = plant.state().body;
  EXPECT_GT((b.w_B - s.body.w_B).norm(), 1.0) << "the test needs a tumbling body";
  EXPECT_NEAR(energy(b) / e0, 1.0, 1e-9);
  EXPECT_LT((momentum_W(b) - l0).norm() / l0.norm(), 1e-9);
}

// First-order lag: after one time constant the speed has covered 1 - 1/e (63.2%) of a step, with
// tau_up speeding up and tau_down slowing down (both multiples of the 250 us grid).
TEST(PlantPhysics, MotorStepResponseHasConfiguredTimeConstants) {
  constexpr double kLow = 200.0, kHigh = 700.0;  // rad/s, inside the limits
  const PlantModel model = test::firefly_model();
  const double reached = 1.0 - std::exp(-1.0);
  for (const bool up : {true, false}) {
    SimConfig config = test::quiet_config();
    config.initial_position_W = Eigen::Vector3d(0.0, 0.0, 100.0);
    Plant plant(model, config);
    const double from = up ? kLow : kHigh, to = up ? kHigh : kLow;
    plant.set_state(test::airborne_state(config.initial_position_W, from));
    const double tau = up ? model.motor_time_constant_up_s : model.motor_time_constant_down_s;
    StepOutputs out;
    const auto tau_ns = static_cast<std::uint64_t>(std::llround(tau * 1e9));
    plant.step(tau_ns, test::uniform_command(to), &out);
    for (int i = 0; i < test::kHexaRotors; ++i) {
      EXPECT_NEAR(plant.state().rotor_speed_rad_s[i], from + reached * (to - from), 1e-9)
          << (up ? "up" : "down") << ", rotor " << i;
    }
    plant.step(tau_ns, test::uniform_command(to), &out);  // 2 tau: 86.5%
    EXPECT_NEAR(plant.state().rotor_speed_rad_s[0], from + (1.0 - std::exp(-2.0)) * (to - from),
                1e-9);
  }
}

// Commands are clamped to [n_min, n_max] while armed; disarmed, the motors stop.
TEST(PlantPhysics, RotorCommandIsClampedToSpeedLimits) {
  const PlantModel model = test::firefly_model();
  SimConfig config = test::quiet_config();
  config.initial_position_W = Eigen::Vector3d(0.0, 0.0, 1000.0);
  Plant plant(model, config);
  run(&plant, 500 * kMs, test::uniform_command(5000.0));  // 40 tau_up
  EXPECT_NEAR(plant.state().rotor_speed_rad_s.maxCoeff(), model.rotor_speed_max_rad_s, 1e-6);
  run(&plant, 1000 * kMs, test::uniform_command(-5.0));  // 40 tau_down
  EXPECT_NEAR(plant.state().rotor_speed_rad_s.maxCoeff(), model.rotor_speed_min_rad_s, 1e-6);
  run(&plant, 1000 * kMs, test::uniform_command(500.0, false));
  EXPECT_LT(plant.state().rotor_speed_rad_s.maxCoeff(), 1e-6);
}

// The whole plant (motor transient feeding RK4 stages, tilting, spinning) converges at 4th order
// in the substep: errors at h = 4, 2, 1 ms against h = 62.5 us shrink ~16x per halving.
TEST(PlantPhysics, SubstepErrorConvergesAtFourthOrder) {
  const PlantModel model = test::firefly_model();
  const double n_h = test::hover_speed(model);
  RotorCommand command = test::uniform_command(n_h);
  command.speed_rad_s << 1.3 * n_h, 0.8 * n_h, 1.1 * n_h, 0.9 * n_h, 1.2 * n_h, 0.7 * n_h;
  const auto final_state = [&](int substeps) {
    SimConfig config = test::quiet_config();
    config.aerodynamics = AerodynamicsConfig{};  // drag on: velocity-dependent forces too
    config.step_s = 0.004;
    config.substeps = substeps;
    config.imu.rate_hz = 250.0;  // periods on every grid used here
    config.pose.rate_hz = 10.0;
    config.rotor_speeds_rate_hz = 250.0;
    config.ground_truth_rate_hz = 250.0;
    config.initial_position_W = Eigen::Vector3d(0.0, 0.0, 100.0);
    Plant plant(model, config);
    plant.set_state(test::airborne_state(config.initial_position_W, 0.5 * n_h));
    StepOutputs out;
    plant.step(400 * kMs, command, &out);
    return plant.state().body;
  };
  const RigidBodyState reference = final_state(64);
  const auto error = [&](const RigidBodyState& b) {
    return (b.p_W - reference.p_W).norm() + (b.v_W - reference.v_W).norm() +
           b.q_WB.angularDistance(reference.q_WB) + (b.w_B - reference.w_B).norm();
  };
  const double e1 = error(final_state(1)), e2 = error(final_state(2)), e4 = error(final_state(4));
  EXPECT_GT(reference.w_B.norm(), 0.5) << "the case must rotate";
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.4) << e1 << " " << e2;
  EXPECT_NEAR(std::log2(e2 / e4), 4.0, 0.4) << e2 << " " << e4;
}

// Starts landed at rest; idle and just-below-weight thrust keep it down (accelerometer +g on z_B);
// more thrust lifts it; less brings it down; it then rests at z = 0: no NaN, no bounce.
TEST(PlantPhysics, GroundContactTakeoffLandingAndRest) {
  const PlantModel model = test::firefly_model();
  const double n_h = test::hover_speed(model);
  Plant plant(model, test::quiet_config());
  ASSERT_TRUE(plant.state().landed);
  StepOutputs out;
  plant.sample_initial(&out);
  ASSERT_EQ(out.imu.size(), 1u);
  EXPECT_NEAR((out.imu[0].f_B - Eigen::Vector3d(0.0, 0.0, model.gravity_m_s2)).norm(), 0.0, 1e-12);

  run(&plant, 1000 * kMs, test::uniform_command(model.rotor_speed_min_rad_s));
  run(&plant, 1000 * kMs, test::uniform_command(0.99 * n_h));
  EXPECT_TRUE(plant.state().landed);
  EXPECT_EQ(plant.state().body.p_W.z(), 0.0);

  run(&plant, 1500 * kMs, test::uniform_command(1.1 * n_h));
  EXPECT_FALSE(plant.state().landed);
  const double climbed = plant.state().body.p_W.z();
  EXPECT_GT(climbed, 0.5);  // 0.21 g for about 1.4 s after the motor lag: ~2 m

  bool touched = false;
  double max_z_after_touchdown = 0.0;
  run(&plant, 8000 * kMs, test::uniform_command(0.9 * n_h), [&](const StepOutputs& o) {
    for (const GroundTruth& g : o.ground_truth) {
      ASSERT_TRUE(g.p_W.allFinite() && g.v_W.allFinite() && g.q_WB.coeffs().allFinite());
      ASSERT_GE(g.p_W.z(), 0.0);
      touched = touched || g.landed;
      if (touched) {
        max_z_after_touchdown = std::max(max_z_after_touchdown, g.p_W.z());
        EXPECT_TRUE(g.landed) << "bounced at t = " << seconds(g.stamp_ns);
        EXPECT_EQ(g.v_W.norm(), 0.0);
        EXPECT_EQ(g.w_B.norm(), 0.0);
      }
    }
  });
  EXPECT_TRUE(touched);
  EXPECT_LE(max_z_after_touchdown, 1e-3);
  EXPECT_EQ(plant.status().takeoffs, 1u);
  EXPECT_EQ(plant.status().touchdowns, 1u);
}

// A hard, tilted, spinning arrival (motors off from 3 m) ends at rest and level, yaw kept.
TEST(PlantPhysics, HardLandingRestsWithoutBlowUp) {
  const PlantModel model = test::firefly_model();
  SimConfig config = test::quiet_config();
  config.initial_position_W = Eigen::Vector3d(0.0, 0.0, 3.0);
  Plant plant(model, config);
  PlantState s = plant.state();
  s.body.w_B = Eigen::Vector3d(0.2, -0.1, 0.0);
  s.body.v_W = Eigen::Vector3d(1.0, 0.5, 0.0);
  s.body.q_WB = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  plant.set_state(s);
  run(&plant, 3000 * kMs, test::uniform_command(0.0, false));
  const PlantState& end = plant.state();
  EXPECT_TRUE(end.landed);
  EXPECT_EQ(end.body.p_W.z(), 0.0);
  EXPECT_TRUE(end.body.p_W.allFinite());
  EXPECT_EQ(end.body.v_W.norm(), 0.0);
  const Eigen::Vector3d z_B = end.body.q_WB * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(z_B.z(), 1.0, 1e-12);  // levelled
}

// Constant wind on a vehicle at rest: F = -(D + k_rd sum n) (v - wind) in the rotor plane, so a
// 2 m/s wind along x_W accelerates a level hovering vehicle by (D_x + k_rd 6 n_h) 2 / m along x.
// Left alone, it drifts until it moves with the air (time constant m / (D_x + k_rd 6 n_h)).
TEST(PlantPhysics, WindGivesSteadyDragForce) {
  const PlantModel model = test::firefly_model();
  const double n_h = test::hover_speed(model);
  SimConfig config = test::quiet_config();
  config.aerodynamics = AerodynamicsConfig{};
  config.wind.mean_W = Eigen::Vector3d(2.0, 0.0, 0.0);
  Plant plant(model, config);
  plant.set_state(test::airborne_state(Eigen::Vector3d(0.0, 0.0, 50.0), n_h));
  const double drag = config.aerodynamics.body_drag.x() +
                      config.aerodynamics.rotor_drag * test::kHexaRotors * n_h;  // N/(m/s)
  const Eigen::Vector3d a0 = plant.acceleration_W();
  EXPECT_NEAR(a0.x(), drag * 2.0 / model.mass_kg, 1e-12);
  EXPECT_NEAR(a0.y(), 0.0, 1e-12);
  EXPECT_NEAR(a0.z(), 0.0, 1e-12);

  // Same force from moving at -2 m/s through still air: drag depends on air-relative velocity.
  SimConfig still = config;
  still.wind.mean_W.setZero();
  Plant moving(model, still);
  PlantState s = test::airborne_state(Eigen::Vector3d(0.0, 0.0, 50.0), n_h);
  s.body.v_W = Eigen::Vector3d(-2.0, 0.0, 0.0);
  moving.set_state(s);
  EXPECT_NEAR(moving.acceleration_W().x(), a0.x(), 1e-12);

  const double time_constant = model.mass_kg / drag;
  run(&plant, static_cast<std::uint64_t>(10.0 * time_constant * 1e9) / kMs * kMs,
      test::uniform_command(n_h));
  EXPECT_NEAR(plant.state().body.v_W.x(), 2.0, 2.0 * 1e-3);  // e^-10 of the gap remains
}

}  // namespace
}  // namespace mavstack::sim
