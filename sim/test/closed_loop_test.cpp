// The plant is flyable: a simple test-only controller (PD position, geometric attitude PD, the
// inverse of the hexa_x mixing) takes off from the ground and holds 1 m, in lockstep in one
// process: each command answers the previous step's sample.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <vector>

#include "mavstack/sim/plant.hpp"
#include "test_vehicle.hpp"

namespace mavstack::sim {
namespace {

using test::kMs;

constexpr double kPositionGain = 4.0;    // 1/s^2: omega 2 rad/s,
constexpr double kVelocityGain = 4.0;    // 1/s:   damping ratio 1
constexpr double kAttitudeGain = 144.0;  // 1/s^2: omega 12 rad/s,
constexpr double kRateGain = 19.2;       // 1/s:   damping ratio 0.8

class TestController {
 public:
  explicit TestController(const PlantModel& model) : model_(model) {
    // Mixing: [tau_x tau_y tau_z F] = M n^2 with the plant's rotor list (see RotorSpec).
    Eigen::Matrix<double, 4, Eigen::Dynamic> mix(4, model.rotors.size());
    for (std::size_t i = 0; i < model.rotors.size(); ++i) {
      const RotorSpec& r = model.rotors[i];
      const auto col = static_cast<Eigen::Index>(i);
      mix.col(col) << r.force_constant * r.position_B.y(), -r.force_constant * r.position_B.x(),
          -r.spin * r.moment_constant * r.force_constant, r.force_constant;
    }
    unmix_ = mix.completeOrthogonalDecomposition().pseudoInverse();
  }

  RotorCommand update(const GroundTruth& g, const Eigen::Vector3d& p_ref) const {
    const Eigen::Vector3d g_W(0.0, 0.0, model_.gravity_m_s2);
    const Eigen::Vector3d a_des = kPositionGain * (p_ref - g.p_W) - kVelocityGain * g.v_W + g_W;
    const Eigen::Matrix3d R = g.q_WB.toRotationMatrix();
    const Eigen::Vector3d z_des = a_des.normalized();
    const Eigen::Vector3d y_des = z_des.cross(Eigen::Vector3d::UnitX()).normalized();  // yaw 0
    Eigen::Matrix3d R_des;
    R_des << y_des.cross(z_des), y_des, z_des;
    const Eigen::Matrix3d E = 0.5 * (R_des.transpose() * R - R.transpose() * R_des);
    const Eigen::Vector3d e_R(E(2, 1), E(0, 2), E(1, 0));
    const Eigen::Matrix3d& I = model_.inertia_kgm2;
    Eigen::Vector4d u;
    u.head<3>() = I * (-kAttitudeGain * e_R - kRateGain * g.w_B) + g.w_B.cross(I * g.w_B);
    u[3] = model_.mass_kg * a_des.dot(R.col(2));
    const Eigen::VectorXd n_squared = (unmix_ * u).cwiseMax(0.0);
    RotorCommand command;
    command.armed = true;
    command.speed_rad_s = n_squared.cwiseSqrt();
    return command;
  }

 private:
  PlantModel model_;
  Eigen::Matrix<double, Eigen::Dynamic, 4> unmix_;
};

// Flies `duration_s` towards p_ref; returns the ground truth recorded at 1 kHz.
std::vector<GroundTruth> fly(const SimConfig& config, const Eigen::Vector3d& p_ref,
                             double duration_s) {
  const PlantModel model = test::firefly_model();
  Plant plant(model, config);
  const TestController controller(model);
  std::vector<GroundTruth> recording;
  StepOutputs out;
  plant.sample_initial(&out);
  GroundTruth last = out.ground_truth.at(0);
  const int steps = static_cast<int>(std::lround(duration_s * 1000.0));
  for (int k = 0; k < steps; ++k) {
    plant.step(kMs, controller.update(last, p_ref), &out);
    last = out.ground_truth.at(0);
    recording.push_back(last);
  }
  return recording;
}

// From the ground to 1 m; after 4 s (PD settling ~ 6 / omega = 3 s) the error stays below 1 cm,
// with no wind: nothing but the plant's own dynamics could disturb it.
TEST(ClosedLoop, TakesOffAndHoversAtOneMetre) {
  const Eigen::Vector3d p_ref(0.0, 0.0, 1.0);
  const std::vector<GroundTruth> rec = fly(SimConfig{}, p_ref, 8.0);
  ASSERT_TRUE(rec.front().landed);
  double max_error = 0.0, max_z = 0.0;
  for (const GroundTruth& g : rec) {
    ASSERT_TRUE(g.p_W.allFinite() && g.q_WB.coeffs().allFinite());
    max_z = std::max(max_z, g.p_W.z());
    if (g.stamp_ns >= 4000 * kMs) {
      EXPECT_FALSE(g.landed);
      max_error = std::max(max_error, (g.p_W - p_ref).norm());
    }
  }
  EXPECT_LT(max_error, 0.01);
  EXPECT_LT(max_z, 1.2);  // critically damped apart from motor lag: little overshoot
}

// In a steady 2 m/s wind the PD loop settles where its position term balances the drag:
// offset = (D_x + k_rd sum n) v_wind / (m K_p), about 11 cm downwind for the defaults.
TEST(ClosedLoop, WindOffsetMatchesDragOverPositionGain) {
  const PlantModel model = test::firefly_model();
  SimConfig config;
  config.wind.mean_W = Eigen::Vector3d(2.0, 0.0, 0.0);
  const Eigen::Vector3d p_ref(0.0, 0.0, 1.0);
  const std::vector<GroundTruth> rec = fly(config, p_ref, 10.0);
  const GroundTruth& end = rec.back();
  const double sum_n = end.rotor_speed_rad_s.sum();
  const double expected =
      (config.aerodynamics.body_drag.x() + config.aerodynamics.rotor_drag * sum_n) *
      config.wind.mean_W.x() / (model.mass_kg * kPositionGain);
  EXPECT_GT(expected, 0.05);
  EXPECT_NEAR(end.p_W.x() - p_ref.x(), expected, 0.1 * expected);
  EXPECT_NEAR(end.p_W.z(), p_ref.z(), 0.01);
  EXPECT_LT(end.v_W.norm(), 1e-3);
}

}  // namespace
}  // namespace mavstack::sim
