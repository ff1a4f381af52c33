#pragma once
// Test fixtures for the EKF: the FireFly plant core (no DDS) flown by a test-only controller on
// ground truth (PD position with acceleration feed-forward, geometric attitude PD with a yaw
// reference, inverse mixing; after sim/test/closed_loop_test.cpp), its IMU and poses fed to
// the EKF in lockstep, estimates and truth recorded at the IMU rate.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "mavstack/estimation/ekf.hpp"
#include "mavstack/sim/plant.hpp"
#include "test_vehicle.hpp"

namespace mavstack::estimation::test {

using sim::test::kMs;
using sim::test::kPi;
using Vector15d = Eigen::Matrix<double, kCoreDim, 1>;

struct Reference {
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()}, v_W{Eigen::Vector3d::Zero()},
      a_W{Eigen::Vector3d::Zero()};
  double yaw{0.0}, yaw_rate{0.0};
};

/// Manoeuvres, all starting landed at the origin (so the EKF initializes at rest).
enum class Manoeuvre {
  kHover,   // on the ground until kTakeoffS, then a PD step to 1 m
  kCircle,  // kHover until kCircleStartS, then a circle of kCircleRadius at up to
            // kCircleRate (3 m/s, 6 m/s^2 centripetal), z +-0.3 m, yaw turning at kYawRate
};
constexpr double kTakeoffS = 1.0;
constexpr double kCircleStartS = 3.0;
constexpr double kCircleRadius = 1.5;   // m
constexpr double kCircleRate = 2.0;     // rad/s
constexpr double kCircleRampS = 2.0;    // rate ramps up linearly over this (s)
constexpr double kYawRate = 1.0;        // rad/s: yaw crosses +-pi 4.1 s into the circle
constexpr double kHoverHeight = 1.0;    // m

inline Reference reference(Manoeuvre m, double t) {
  Reference r;
  if (t < kTakeoffS) {
    r.p_W = Eigen::Vector3d(0.0, 0.0, -0.05);  // thrust below the weight: stays landed
    return r;
  }
  r.p_W = Eigen::Vector3d(0.0, 0.0, kHoverHeight);
  if (m == Manoeuvre::kHover || t < kCircleStartS) return r;
  const double tau = t - kCircleStartS;
  // Phase with a linear rate ramp: phi' = rate * min(1, tau / ramp).
  double phi, phi_dot, phi_ddot;
  if (tau < kCircleRampS) {
    phi = 0.5 * kCircleRate * tau * tau / kCircleRampS;
    phi_dot = kCircleRate * tau / kCircleRampS;
    phi_ddot = kCircleRate / kCircleRampS;
  } else {
    phi = 0.5 * kCircleRate * kCircleRampS + kCircleRate * (tau - kCircleRampS);
    phi_dot = kCircleRate;
    phi_ddot = 0.0;
  }
  const double c = std::cos(phi), s = std::sin(phi), R = kCircleRadius, h = 0.3;
  r.p_W = Eigen::Vector3d(R * (c - 1.0), R * s, kHoverHeight + h * s);
  r.v_W = Eigen::Vector3d(-R * s, R * c, h * c) * phi_dot;
  r.a_W = Eigen::Vector3d(-R * s, R * c, h * c) * phi_ddot -
          Eigen::Vector3d(R * c, R * s, h * s) * phi_dot * phi_dot;
  // Yaw ramps like the phase: a yaw-rate step would saturate the rotors (small drag torque).
  const double ramp = std::min(tau, kCircleRampS);
  r.yaw = std::remainder(0.5 * kYawRate * ramp * ramp / kCircleRampS + kYawRate * (tau - ramp),
                         2.0 * kPi);
  r.yaw_rate = kYawRate * ramp / kCircleRampS;
  return r;
}

class TestController {
 public:
  explicit TestController(const sim::PlantModel& model) : model_(model) {
    Eigen::Matrix<double, 4, Eigen::Dynamic> mix(4, model.rotors.size());
    for (std::size_t i = 0; i < model.rotors.size(); ++i) {
      const sim::RotorSpec& r = model.rotors[i];
      mix.col(static_cast<Eigen::Index>(i)) << r.force_constant * r.position_B.y(),
          -r.force_constant * r.position_B.x(), -r.spin * r.moment_constant * r.force_constant,
          r.force_constant;
    }
    unmix_ = mix.completeOrthogonalDecomposition().pseudoInverse();
  }

  sim::RotorCommand update(const sim::GroundTruth& g, const Reference& ref) const {
    constexpr double kP = 6.0, kD = 5.0, kAtt = 144.0, kRate = 19.2;
    const Eigen::Vector3d g_W(0.0, 0.0, model_.gravity_m_s2);
    const Eigen::Vector3d a_des = ref.a_W + kP * (ref.p_W - g.p_W) + kD * (ref.v_W - g.v_W) + g_W;
    const Eigen::Matrix3d R = g.q_WB.toRotationMatrix();
    const Eigen::Vector3d z_des = a_des.normalized();
    const Eigen::Vector3d x_c(std::cos(ref.yaw), std::sin(ref.yaw), 0.0);
    const Eigen::Vector3d y_des = z_des.cross(x_c).normalized();
    Eigen::Matrix3d R_des;
    R_des << y_des.cross(z_des), y_des, z_des;
    const Eigen::Matrix3d E = 0.5 * (R_des.transpose() * R - R.transpose() * R_des);
    const Eigen::Vector3d e_R(E(2, 1), E(0, 2), E(1, 0));
    const Eigen::Vector3d w_ref_B = R.transpose() * Eigen::Vector3d(0.0, 0.0, ref.yaw_rate);
    const Eigen::Matrix3d& I = model_.inertia_kgm2;
    Eigen::Vector4d u;
    u.head<3>() = I * (-kAtt * e_R - kRate * (g.w_B - w_ref_B)) + g.w_B.cross(I * g.w_B);
    u[3] = model_.mass_kg * a_des.dot(R.col(2));
    const Eigen::VectorXd n_squared = (unmix_ * u).cwiseMax(0.0);
    sim::RotorCommand command;
    command.armed = true;
    command.speed_rad_s = n_squared.cwiseSqrt();
    return command;
  }

 private:
  sim::PlantModel model_;
  Eigen::Matrix<double, Eigen::Dynamic, 4> unmix_;
};

inline ImuInput to_input(const sim::ImuSample& s) { return {s.stamp_ns, s.w_B, s.f_B}; }
inline PoseInput to_input(const sim::PoseMeasurement& m) {
  PoseInput p;
  p.stamp_ns = m.stamp_ns;
  p.p_W = m.p_W;
  p.q_WS = m.q_WB;
  return p;
}

/// The error e with truth = estimate (+) e, ordered as ErrorIndex (local attitude error).
inline Vector15d error_state(const sim::GroundTruth& g, const StateEstimate& e) {
  Vector15d d;
  d.segment<3>(kDp) = g.p_W - e.p_W;
  d.segment<3>(kDv) = g.v_W - e.v_W;
  const Eigen::AngleAxisd aa(e.q_WB.conjugate() * g.q_WB);
  Eigen::Vector3d theta = aa.angle() * aa.axis();
  if (aa.angle() > kPi) theta = (aa.angle() - 2.0 * kPi) * aa.axis();
  d.segment<3>(kDtheta) = theta;
  d.segment<3>(kDbw) = g.gyro_bias_B - e.b_w_B;
  d.segment<3>(kDba) = g.accel_bias_B - e.b_a_B;
  return d;
}

struct Sample {
  sim::GroundTruth truth;
  StateEstimate estimate;
  double nees{-1.0};  // only at the NEES evaluation times, else < 0
};

struct NisSample {
  std::uint64_t stamp_ns;
  double nis;
};

struct Flight {
  std::vector<Sample> samples;  // one per IMU sample, after that sample (before poses)
  std::vector<NisSample> nis;   // one per fused pose
  std::vector<StateEstimate> after_pose;  // estimate right after each step that fused a pose
  EkfStatistics stats;
};

struct RunOptions {
  Manoeuvre manoeuvre{Manoeuvre::kHover};
  double duration_s{10.0};
  sim::SimConfig sim;
  EkfConfig ekf;
  std::uint64_t nees_period_ns{100 * kMs};  // NEES evaluated every this after nees_start
  std::uint64_t nees_start_ns{2000 * kMs};
  // Poses of a step pass through here before the EKF: edit the list (drop, reorder, corrupt).
  std::function<void(std::vector<PoseInput>*)> pose_hook;
  // Called before every IMU sample goes to the EKF (tests feed it hostile samples of their own).
  std::function<void(PoseImuEkf*, const ImuInput&)> imu_hook;
  // Called after every step with the EKF (tests inspect it mid-run).
  std::function<void(const PoseImuEkf&, const sim::GroundTruth&)> step_hook;
};

inline Flight fly(const RunOptions& o) {
  const sim::PlantModel model = sim::test::firefly_model();
  sim::Plant plant(model, o.sim);
  const TestController controller(model);
  PoseImuEkf ekf(o.ekf);
  Flight run;
  run.samples.reserve(static_cast<std::size_t>(o.duration_s * 1000.0) + 2);
  sim::StepOutputs out;
  plant.sample_initial(&out);
  const int steps = static_cast<int>(std::lround(o.duration_s * 1000.0));
  std::vector<PoseInput> poses;
  for (int k = 0; k <= steps; ++k) {
    if (k > 0) {
      const sim::GroundTruth& last = run.samples.back().truth;
      const double t = static_cast<double>(last.stamp_ns) * 1e-9;
      plant.step(kMs, controller.update(last, reference(o.manoeuvre, t)), &out);
    }
    for (std::size_t i = 0; i < out.imu.size(); ++i) {
      Sample s;
      s.truth = out.ground_truth.at(i);
      if (o.imu_hook) o.imu_hook(&ekf, to_input(out.imu[i]));
      s.estimate = ekf.add_imu(to_input(out.imu[i]));
      if (s.estimate.mode != EstimatorMode::kInitializing && s.truth.stamp_ns >= o.nees_start_ns &&
          (s.truth.stamp_ns - o.nees_start_ns) % o.nees_period_ns == 0) {
        const Vector15d e = error_state(s.truth, s.estimate);
        s.nees = e.dot(ekf.core_covariance().ldlt().solve(e));
      }
      run.samples.push_back(s);
    }
    poses.clear();
    for (const sim::PoseMeasurement& m : out.pose) poses.push_back(to_input(m));
    if (o.pose_hook) o.pose_hook(&poses);
    bool fused = false;
    for (const PoseInput& p : poses) {
      if (ekf.add_pose(p) == PoseResult::kFused) {
        run.nis.push_back({p.stamp_ns, ekf.statistics().last_nis});
        fused = true;
      }
    }
    if (fused) run.after_pose.push_back(ekf.estimate());
    if (o.step_hook) o.step_hook(ekf, run.samples.back().truth);
  }
  run.stats = ekf.statistics();
  return run;
}

/// chi2 quantile by Wilson-Hilferty (relative error < 1e-3 for dof >= 30, used for N * dof).
inline double chi2_quantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}
constexpr double kZ975 = 1.959963985;  // standard normal 97.5% quantile

}  // namespace mavstack::estimation::test
