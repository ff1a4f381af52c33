// Identification from simulated excited flights (plant core, FireFly, default sensor noise plus
// initial IMU biases, quantized rotor speeds), and the stack's own cores flying the fast
// trajectory with the identified k. Truth: vehicle::lumped_parameters of the physical FireFly
// (Eqs. 16-18). In-process, no DDS.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/position_control/inversion_controller.hpp"
#include "mavstack/rate_control/rate_controller.hpp"
#include "mavstack/sim/plant.hpp"
#include "mavstack/sysid/excitation.hpp"
#include "mavstack/sysid/identification.hpp"
#include "mavstack/sysid/sysid_config.hpp"
#include "mavstack/sysid/sysid_estimator.hpp"
#include "mavstack/trajectory/trajectory_request_config.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::sysid {
namespace {

constexpr double kMaxFlight_s = 30.0;                   // identification needs at most 30 s of flight
constexpr double kTolerance = 0.03;                     // and gets every k within 3 %
const char* const kNames[4] = {"k_wx", "k_wy", "k_wz", "k_T"};
// Uncalibrated IMU: the rest period must find the gyro bias, the k_T fit the z accelerometer bias.
const Eigen::Vector3d kGyroBias(0.01, -0.02, 0.015);  // rad/s
const Eigen::Vector3d kAccelBias(0.05, -0.05, 0.1);   // m/s^2

std::string deploy_path(const std::string& relative) { return paths::data_file(relative); }

struct Identified {
  SysidResult result;
  std::vector<TracePoint> trace;
  ExcitationStats stats;
  double ratio_of_means{0.0};
  double mean_of_ratios{0.0};
  Eigen::Vector4d truth;
  allocation::AllocationSetup setup;
};

// Flies deploy/scenarios/excitation.yaml once (shared by the tests below) and identifies k.
const Identified& identified() {
  static const std::unique_ptr<Identified> run = [] {
    auto r = std::make_unique<Identified>();
    const ExcitationScenario scenario = load_excitation_file(deploy_path("scenarios/excitation.yaml"));
    allocation::GeometryRegistry registry;
    allocation::register_builtin_geometries(registry);
    r->setup = allocation::load_allocation_file(scenario.vehicle_file, &registry);
    r->truth = vehicle::lumped_parameters(r->setup.vehicle);
    sim::SimConfig config = scenario.sim_file.empty() ? sim::SimConfig{} : sim::load_sim_file(scenario.sim_file);
    config.imu.gyro_initial_bias = kGyroBias;
    config.imu.accel_initial_bias = kAccelBias;
    const sim::PlantModel model = plant_model(r->setup.vehicle, *r->setup.geometry);
    OfflineIdentification identification(r->setup);
    r->stats = fly_excitation(model, config, scenario, [&](const sim::StepOutputs& out) {
      for (const sim::RotorSpeedMeasurement& m : out.rotor_speeds) identification.add_rotor_speeds(m.stamp_ns, m.speed_rad_s);
      for (const sim::ImuSample& imu : out.imu) identification.add_imu(imu.stamp_ns, imu.w_B, imu.f_B);
    });
    const SysidEstimator& estimator = identification.estimator();
    r->result = estimator.result();
    r->trace = estimator.trace();
    r->ratio_of_means = estimator.thrust_ratio_of_means();
    r->mean_of_ratios = estimator.thrust_mean_of_ratios();
    std::printf("%s", format_result(r->result).c_str());
    return r;
  }();
  return *run;
}

// The shipped excitation flies what the paper describes (about +-2 rad/s roll and pitch, a thrust
// sine) within 30 s, airborne and near its hover point, without saturating the rotors.
TEST(SysidFlight, ExcitationIsBoundedAndReachesTheRates) {
  const ExcitationScenario scenario = load_excitation_file(deploy_path("scenarios/excitation.yaml"));
  EXPECT_LE(scenario.duration_s, kMaxFlight_s);
  const Identified& run = identified();
  EXPECT_FALSE(run.stats.touched_ground);
  EXPECT_LT(run.stats.max_position_error_m, 1.5);
  EXPECT_GT(run.stats.max_rate_B.x(), 1.8);
  EXPECT_GT(run.stats.max_rate_B.y(), 1.8);
  EXPECT_GT(run.stats.max_rate_B.z(), 0.9);
  EXPECT_LT(run.stats.max_rate_B.maxCoeff(), 4.0);
  EXPECT_GT(run.stats.min_rotor_speed_rad_s, run.setup.vehicle.rotor_speed_min_rad_s);
  EXPECT_LT(run.stats.max_rotor_speed_rad_s, run.setup.vehicle.rotor_speed_max_rad_s);
}

// Every k within 3 % of the value the physical parameters imply, after at most 30 s of flight.
TEST(SysidFlight, EveryKWithinThreePercentOfThePhysicalValue) {
  const Identified& run = identified();
  EXPECT_LE(run.result.estimation_duration_s, kMaxFlight_s);
  for (int i = 0; i < 4; ++i) {
    const Estimate& e = run.result.k[static_cast<std::size_t>(i)];
    ASSERT_TRUE(e.valid) << kNames[i];
    EXPECT_NEAR(e.value / run.truth[i], 1.0, kTolerance) << kNames[i] << " = " << e.value << ", truth " << run.truth[i];
    EXPECT_FALSE(std::isnan(e.convergence_time_s)) << kNames[i];
  }
  // The rest period found the gyro bias (its random walk moves it by ~1e-4 rad/s meanwhile).
  EXPECT_LT((run.result.gyro_bias_B - kGyroBias).norm(), 1e-3);
  EXPECT_NEAR(run.result.accel_bias_z, kAccelBias.z(), 0.03);
}

// After convergence the 3-sigma band contains the truth, at every later trace point.
TEST(SysidFlight, ThreeSigmaBandContainsTruthAfterConvergence) {
  const Identified& run = identified();
  for (int i = 0; i < 4; ++i) {
    const double t_c = run.result.k[static_cast<std::size_t>(i)].convergence_time_s;
    ASSERT_FALSE(std::isnan(t_c)) << kNames[i];
    int checked = 0;
    for (const TracePoint& p : run.trace) {
      if (p.t_s < t_c) continue;
      ++checked;
      ASSERT_LE(std::abs(p.k[i] - run.truth[i]), 3.0 * p.sigma[i])
          << kNames[i] << " at t = " << p.t_s << " s: " << p.k[i] << " +- " << p.sigma[i] << ", truth " << run.truth[i];
    }
    EXPECT_GT(checked, 10) << kNames[i];
    const Estimate& e = run.result.k[static_cast<std::size_t>(i)];
    EXPECT_LE(std::abs(e.value - run.truth[i]), 3.0 * e.sigma) << kNames[i];
  }
}

// Plain averaging of k_T (sum f_z / sum A_4 n~, or the mean of per-sample ratios) has no way to
// separate the accelerometer's z bias b from k_T: it is off by b / (k_T mean A_4 n) ~ b / g, as
// predicted here from the simulated bias; the ML fit (bias and regressor noise modelled) is not.
TEST(SysidFlight, AveragingIsBiasedWhereMaximumLikelihoodIsNot) {
  const Identified& run = identified();
  const double k_T = run.truth[3];
  const double ml_error = run.result.k[3].value / k_T - 1.0;
  const double means_error = run.ratio_of_means / k_T - 1.0;
  const double ratios_error = run.mean_of_ratios / k_T - 1.0;
  const double predicted = kAccelBias.z() / 9.81;  // b / (k_T mean s): mean specific force ~ g
  std::printf("k_T error: ML %+.3f %%, ratio of means %+.3f %%, mean of ratios %+.3f %% (predicted %+.3f %%)\n",
              100.0 * ml_error, 100.0 * means_error, 100.0 * ratios_error, 100.0 * predicted);
  EXPECT_LT(std::abs(ml_error), 0.003);
  EXPECT_NEAR(means_error, predicted, 0.3 * predicted);
  EXPECT_NEAR(ratios_error, predicted, 0.3 * predicted);
  EXPECT_GT(std::abs(means_error), 3.0 * std::abs(ml_error));
}

// The identified vehicle file is loadable: the lumped form of firefly_lumped.yaml.
TEST(SysidFlight, WritesALoadableLumpedVehicle) {
  const Identified& run = identified();
  const std::string text = lumped_vehicle_yaml(run.setup.vehicle, run.result, "test");
  const vehicle::VehicleDescription v =
      vehicle::load_vehicle_description(config::ConfigNode::load_string(text, "identified.yaml"));
  ASSERT_TRUE(v.lumped_k.has_value());
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((*v.lumped_k)[i] / run.result.k[static_cast<std::size_t>(i)].value, 1.0, 1e-5) << kNames[i];
  }
  EXPECT_EQ(v.geometry, run.setup.vehicle.geometry);
  EXPECT_DOUBLE_EQ(v.rotor_speed_max_rad_s, run.setup.vehicle.rotor_speed_max_rad_s);
  EXPECT_NEAR(v.rotor_speed_unit_rad_s, run.setup.vehicle.rotor_speed_unit_rad_s, 1e-6);
}

// Position RMS (m, 3-D) of the stack's cores (InversionController -> RateController -> Allocator)
// flying `trajectory` on the FireFly plant with perfect state, the allocator built from `vehicle`.
double fast_trajectory_rms(const vehicle::VehicleDescription& vehicle, const allocation::Geometry& geometry,
                           const sim::PlantModel& model, const trajectory::PiecewisePolynomial& trajectory) {
  const allocation::Allocator allocator(geometry, allocation::allocator_parameters(vehicle));
  position_control::InversionController outer(position_control::InversionControllerConfig{});
  const rate_control::RateController inner(rate_control::RateControllerConfig{});
  const trajectory::FlatState start = trajectory.sample(0.0);
  sim::SimConfig config;
  config.initial_position_W = start.p_W;
  sim::Plant plant(model, config);
  const double n_hover = std::sqrt(model.mass_kg * model.gravity_m_s2 /
                                   (static_cast<double>(model.rotors.size()) * model.rotors[0].force_constant));
  sim::PlantState s;
  s.body.p_W = start.p_W;
  s.rotor_speed_rad_s = sim::RotorVector::Constant(static_cast<Eigen::Index>(model.rotors.size()), n_hover);
  plant.set_state(s);
  constexpr std::uint64_t kStepNs = 1000000;
  constexpr std::uint64_t kStartNs = 1000000000;  // 1 s of hover first
  const position_control::ActiveTrajectory active{&trajectory, kStartNs};
  const auto end_ns = kStartNs + static_cast<std::uint64_t>((trajectory.duration() + 1.0) * 1e9);
  sim::StepOutputs out;
  plant.sample_initial(&out);
  sim::GroundTruth g = out.ground_truth.at(0);
  double sum_squared = 0.0;
  long count = 0;
  while (g.stamp_ns < end_ns) {
    position_control::ControllerState state;
    state.stamp_ns = g.stamp_ns;
    state.p_W = g.p_W;
    state.v_W = g.v_W;
    state.a_W = g.a_W;
    state.q_WB = g.q_WB;
    const position_control::PositionCommand c = outer.update(state, active);
    const rate_control::RateOutput u = inner.update({c.w_cmd_B, c.thrust}, g.w_B);
    const allocation::AllocationResult a =
        allocator.allocate(Eigen::Vector4d(u.w_dot_cmd_B.x(), u.w_dot_cmd_B.y(), u.w_dot_cmd_B.z(), u.thrust));
    sim::RotorCommand command;
    command.armed = true;
    command.speed_rad_s = a.rotor_speeds_rad_s;
    if (g.stamp_ns >= kStartNs) {
      sum_squared += (c.p_ref_W - g.p_W).squaredNorm();
      ++count;
    }
    plant.step(kStepNs, command, &out);
    g = out.ground_truth.at(0);
    if (!g.p_W.allFinite()) return INFINITY;
  }
  return std::sqrt(sum_squared / static_cast<double>(count));
}

// With the identified k instead of the true parameters the stack tracks the fast
// trajectory (deploy/trajectories/fast_3d.yaml, up to 3.5 m/s) within 10 % of the true-k RMS.
TEST(SysidFlight, IdentifiedKTracksFastTrajectoryLikeTheTrueParameters) {
  const Identified& run = identified();
  const trajectory::TrajectoryRequest request = trajectory::load_trajectory_request(
      config::ConfigNode::load_file(deploy_path("trajectories/fast_3d.yaml")));
  const trajectory::PlanOutcome plan = trajectory::plan_trajectory(request, trajectory::TrajectoryServiceConfig{});
  ASSERT_TRUE(plan.plan.has_value()) << plan.rejection->message();
  const sim::PlantModel model = plant_model(run.setup.vehicle, *run.setup.geometry);
  const vehicle::VehicleDescription identified_vehicle = vehicle::load_vehicle_description(
      config::ConfigNode::load_string(lumped_vehicle_yaml(run.setup.vehicle, run.result, "test"), "identified.yaml"));
  const double rms_true = fast_trajectory_rms(run.setup.vehicle, *run.setup.geometry, model, plan.plan->trajectory);
  const double rms_identified =
      fast_trajectory_rms(identified_vehicle, *run.setup.geometry, model, plan.plan->trajectory);
  std::printf("fast_3d RMS: true k %.2f cm, identified k %.2f cm\n", 100.0 * rms_true, 100.0 * rms_identified);
  EXPECT_LT(rms_true, 0.2);  // sanity: the loop flies it at all
  EXPECT_LE(rms_identified, 1.1 * rms_true);
  EXPECT_GE(rms_identified, 0.9 * rms_true);
}

}  // namespace
}  // namespace mavstack::sysid
