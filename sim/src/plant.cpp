#include "mavstack/sim/plant.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "mavstack/sim/sensor_models.hpp"

namespace mavstack::sim {
namespace {

constexpr double kNsPerS = 1e9;
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinGustAirspeed = 0.5;  // m/s: keeps L / V finite when hovering in still air

// Noise source indices for make_noise_generator (index 0 is the gusts'). Never renumber: that
// would change every recorded run.
enum NoiseSource : std::uint64_t {
  kGyroNoise = 1,
  kGyroBias = 2,
  kAccelNoise = 3,
  kAccelBias = 4,
  kPosePosition = 5,
  kPoseAttitude = 6,
  kPoseOutlier = 7,
};

void require(bool condition, const std::string& what) {
  if (!condition) {
    throw std::invalid_argument("sim::Plant: " + what);
  }
}

// Seconds to ns, decimal rounding absorbed, then up to the next grid time.
std::uint64_t to_grid_ns(double seconds, std::uint64_t grid_ns) {
  const auto ns = static_cast<std::uint64_t>(std::llround(seconds * kNsPerS));
  return (ns + grid_ns - 1) / grid_ns * grid_ns;
}

std::uint64_t period_ns(double rate_hz, std::uint64_t grid_ns, const char* name) {
  require(rate_hz > 0.0, std::string(name) + " must be > 0");
  const auto period = static_cast<std::uint64_t>(std::llround(kNsPerS / rate_hz));
  require(period > 0 && period % grid_ns == 0,
          std::string(name) + ": period must be a multiple of the substep");
  return period;
}

const PlantModel& validated(const PlantModel& m) {
  require(m.mass_kg > 0.0 && std::isfinite(m.mass_kg), "mass must be finite and > 0");
  require(m.inertia_kgm2.allFinite() && m.inertia_kgm2.isApprox(m.inertia_kgm2.transpose()) &&
              m.inertia_kgm2.llt().info() == Eigen::Success,
          "inertia must be symmetric positive definite");
  require(m.gravity_m_s2 >= 0.0, "gravity must be >= 0");
  require(!m.rotors.empty() && m.rotors.size() <= static_cast<std::size_t>(kMaxRotors),
          "needs 1.." + std::to_string(kMaxRotors) + " rotors");
  for (const RotorSpec& r : m.rotors) {
    require(r.position_B.allFinite(), "rotor position must be finite");
    require(r.spin == 1 || r.spin == -1, "rotor spin must be +1 or -1");
    require(r.force_constant > 0.0 && r.moment_constant >= 0.0, "rotor constants must be > 0");
  }
  require(m.rotor_speed_min_rad_s >= 0.0 && m.rotor_speed_max_rad_s > m.rotor_speed_min_rad_s,
          "rotor speed limits must satisfy 0 <= min < max");
  require(m.motor_time_constant_up_s > 0.0 && m.motor_time_constant_down_s > 0.0,
          "motor time constants must be > 0");
  require(m.rotor_speed_unit_rad_s > 0.0, "rotor speed unit must be > 0");
  return m;
}

double gust_airspeed(const WindConfig& wind) {
  return wind.gusts.airspeed_m_s > 0.0 ? wind.gusts.airspeed_m_s
                                       : std::max(wind.mean_W.norm(), kMinGustAirspeed);
}

Eigen::Quaterniond levelled(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.toRotationMatrix();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

}  // namespace

void StepOutputs::clear() {
  imu.clear();
  pose.clear();
  rotor_speeds.clear();
  ground_truth.clear();
  faults.clear();
}

Plant::Plant(PlantModel model, const SimConfig& config)
    : model_(validated(model)),
      inertia_inverse_(model_.inertia_kgm2.inverse()),
      body_drag_(config.aerodynamics.body_drag),
      rotor_drag_(config.aerodynamics.rotor_drag),
      mean_wind_W_(config.wind.mean_W),
      gusts_enabled_(config.wind.gusts.enabled),
      gusts_(config.wind.gusts.sigma_m_s, config.wind.gusts.length_scale_m,
             gust_airspeed(config.wind), config.step_s, config.seed),
      gyro_noise_rng_(make_noise_generator(config.seed, kGyroNoise)),
      gyro_bias_rng_(make_noise_generator(config.seed, kGyroBias)),
      accel_noise_rng_(make_noise_generator(config.seed, kAccelNoise)),
      accel_bias_rng_(make_noise_generator(config.seed, kAccelBias)),
      pose_position_rng_(make_noise_generator(config.seed, kPosePosition)),
      pose_attitude_rng_(make_noise_generator(config.seed, kPoseAttitude)),
      pose_outlier_rng_(make_noise_generator(config.seed, kPoseOutlier)),
      pose_outliers_(config.faults.pose_outliers) {
  require(config.substeps >= 1 && config.step_s > 0.0, "integration step and substeps must be > 0");
  step_ns_ = static_cast<std::uint64_t>(std::llround(config.step_s * kNsPerS));
  substep_ns_ = sim::substep_ns(config);
  require(substep_ns_ > 0 && step_ns_ % substep_ns_ == 0, "step must divide into substeps");
  h_ = static_cast<double>(substep_ns_) / kNsPerS;
  imu_period_ns_ = period_ns(config.imu.rate_hz, substep_ns_, "imu rate");
  pose_period_ns_ = period_ns(config.pose.rate_hz, substep_ns_, "pose rate");
  rotor_speeds_period_ns_ =
      period_ns(config.rotor_speeds_rate_hz, substep_ns_, "rotor speeds rate");
  ground_truth_period_ns_ =
      period_ns(config.ground_truth_rate_hz, substep_ns_, "ground truth rate");
  require(config.pose.latency_s >= 0.0, "pose latency must be >= 0");
  pose_latency_ns_ = to_grid_ns(config.pose.latency_s, substep_ns_);
  require(body_drag_.allFinite() && (body_drag_.array() >= 0.0).all() && rotor_drag_ >= 0.0,
          "drag coefficients must be >= 0");
  require(mean_wind_W_.allFinite(), "wind must be finite");

  decay_half_up_ = std::exp(-0.5 * h_ / model_.motor_time_constant_up_s);
  decay_full_up_ = decay_half_up_ * decay_half_up_;
  decay_half_down_ = std::exp(-0.5 * h_ / model_.motor_time_constant_down_s);
  decay_full_down_ = decay_half_down_ * decay_half_down_;

  const int n = rotor_count();
  rotor_target_ = RotorVector::Zero(n);
  thrust_fraction_ = RotorVector::Ones(n);
  for (std::size_t i = 0; i < model_.rotors.size(); ++i) {
    const RotorSpec& r = model_.rotors[i];
    rotor_x_[i] = r.position_B.x();
    rotor_y_[i] = r.position_B.y();
    rotor_z_[i] = r.position_B.z();
    thrust_gain_[i] = r.force_constant;
    yaw_gain_[i] = -r.spin * r.moment_constant;
  }
  state_.rotor_speed_rad_s = RotorVector::Zero(n);
  state_.body.p_W = config.initial_position_W;
  state_.body.q_WB =
      Eigen::AngleAxisd(config.initial_yaw_deg * kPi / 180.0, Eigen::Vector3d::UnitZ());
  require(state_.body.p_W.allFinite() && state_.body.p_W.z() >= 0.0,
          "initial position must be finite with z >= 0");
  state_.landed = state_.body.p_W.z() == 0.0;
  wind_W_ = mean_wind_W_ + (gusts_enabled_ ? gusts_.gust_W() : Eigen::Vector3d::Zero());

  const double imu_dt = static_cast<double>(imu_period_ns_) / kNsPerS;
  // White noise of density N sampled at rate 1/dt has std N / sqrt(dt); a random walk of
  // density K grows by K sqrt(dt) per sample.
  gyro_sigma_ = config.imu.gyro_noise_density / std::sqrt(imu_dt);
  accel_sigma_ = config.imu.accel_noise_density / std::sqrt(imu_dt);
  gyro_bias_step_ = config.imu.gyro_random_walk * std::sqrt(imu_dt);
  accel_bias_step_ = config.imu.accel_random_walk * std::sqrt(imu_dt);
  gyro_bias_B_ = config.imu.gyro_initial_bias;
  accel_bias_B_ = config.imu.accel_initial_bias;
  position_sigma_ = config.pose.position_sigma_m;
  attitude_sigma_rad_ = config.pose.attitude_sigma_deg * kPi / 180.0;

  for (const RotorLossFault& f : config.faults.rotor_losses) {
    require(f.rotor_index >= 0 && f.rotor_index < n,
            "faults.rotor_loss: rotor_index " + std::to_string(f.rotor_index) +
                " out of range for " + std::to_string(n) + " rotors");
    require(f.thrust_fraction >= 0.0 && f.thrust_fraction <= 1.0,
            "faults.rotor_loss: thrust_fraction must be in [0, 1]");
    faults_.push_back({to_grid_ns(f.time_s, substep_ns_), FaultEvent::Kind::kRotorLoss,
                       f.rotor_index, f.thrust_fraction});
  }
  for (const MotorStopFault& f : config.faults.motor_stops) {
    require(f.rotor_index >= 0 && f.rotor_index < n,
            "faults.motor_stop: rotor_index " + std::to_string(f.rotor_index) + " out of range for " +
                std::to_string(n) + " rotors");
    faults_.push_back({to_grid_ns(f.time_s, substep_ns_), FaultEvent::Kind::kMotorStop, f.rotor_index, 0.0});
  }
  for (const PoseDropoutFault& f : config.faults.pose_dropouts) {
    require(f.start_s >= 0.0 && f.duration_s > 0.0, "faults.pose_dropout: bad start or duration");
    faults_.push_back(
        {to_grid_ns(f.start_s, substep_ns_), FaultEvent::Kind::kPoseDropoutBegin, -1, 0.0});
    faults_.push_back({to_grid_ns(f.start_s + f.duration_s, substep_ns_),
                       FaultEvent::Kind::kPoseDropoutEnd, -1, 0.0});
  }
  std::stable_sort(
      faults_.begin(), faults_.end(),
      [](const ScheduledFault& a, const ScheduledFault& b) { return a.time_ns < b.time_ns; });
  for (const ImuSpikeFault& f : config.faults.imu_spikes) {
    require(f.time_s >= 0.0, "faults.imu_spike: time must be >= 0");
    spikes_.push_back({to_grid_ns(f.time_s, imu_period_ns_), f.gyro_B, f.accel_B});
  }
  std::stable_sort(
      spikes_.begin(), spikes_.end(),
      [](const ScheduledSpike& a, const ScheduledSpike& b) { return a.time_ns < b.time_ns; });
}

void Plant::set_state(const PlantState& state) {
  assert(state.rotor_speed_rad_s.size() == rotor_count());
  state_ = state;
  state_.body.q_WB.normalize();
  rotor_target_ = state.rotor_speed_rad_s;
}

Plant::Wrench Plant::wrench(const RigidBodyState& x, const Eigen::Matrix3d& R_WB,
                            const RotorVector& speed_rad_s) const {
  const Eigen::Vector3d v_air_B = R_WB.transpose() * (x.v_W - wind_W_);
  const Eigen::Vector3d& w = x.w_B;
  // Scalar sums over the structure-of-arrays rotor table: the hot loop of the plant (16 calls
  // per ms), several times faster than per-rotor Eigen cross products.
  double fx = 0.0, fy = 0.0, fz = 0.0, tx = 0.0, ty = 0.0, tz = 0.0;
  for (int i = 0; i < rotor_count(); ++i) {
    const double n = speed_rad_s[i];
    const double thrust = thrust_gain_[i] * n * n;
    const double rx = rotor_x_[i], ry = rotor_y_[i], rz = rotor_z_[i];
    // r x (0, 0, F) plus the reaction of the rotor's drag torque (see RotorSpec).
    fz += thrust;
    tx += ry * thrust;
    ty -= rx * thrust;
    tz += yaw_gain_[i] * thrust;
    // Rotor drag opposes the in-plane air velocity of the hub (v_air + w x r), times the speed.
    const double k = rotor_drag_ * n;
    const double dx = -k * (v_air_B.x() + w.y() * rz - w.z() * ry);
    const double dy = -k * (v_air_B.y() + w.z() * rx - w.x() * rz);
    fx += dx;
    fy += dy;
    tx -= rz * dy;  // r x (dx, dy, 0)
    ty += rz * dx;
    tz += rx * dy - ry * dx;
  }
  Wrench result;
  result.force_B = Eigen::Vector3d(fx, fy, fz) - body_drag_.cwiseProduct(v_air_B);
  result.torque_B = Eigen::Vector3d(tx, ty, tz);
  return result;
}

RigidBodyRate Plant::rate(const RigidBodyState& x, const RotorVector& speed_rad_s) const {
  // Forces from the normalized attitude: RK4 stage quaternions drift off the unit sphere.
  const Eigen::Matrix3d R_WB = x.q_WB.normalized().toRotationMatrix();
  const Wrench w = wrench(x, R_WB, speed_rad_s);
  const Eigen::Vector3d force_W =
      R_WB * w.force_B - Eigen::Vector3d(0.0, 0.0, model_.mass_kg * model_.gravity_m_s2);
  return rigid_body_rate(x, force_W, w.torque_B, model_.mass_kg, model_.inertia_kgm2,
                         inertia_inverse_);
}

Eigen::Vector3d Plant::acceleration_W() const {
  if (state_.landed) {
    return Eigen::Vector3d::Zero();
  }
  return rate(state_.body, state_.rotor_speed_rad_s).v_dot_W;
}

void Plant::integrate_substep() {
  const RotorVector n0 = state_.rotor_speed_rad_s;
  // Exact first-order response: the gap to the target shrinks by exp(-t / tau) and keeps its
  // sign, so tau_up or tau_down holds for the whole substep.
  RotorVector n_mid(n0.size());
  RotorVector n1(n0.size());
  for (int i = 0; i < n0.size(); ++i) {
    const bool up = rotor_target_[i] > n0[i];
    const double gap = n0[i] - rotor_target_[i];
    n_mid[i] = rotor_target_[i] + gap * (up ? decay_half_up_ : decay_half_down_);
    n1[i] = rotor_target_[i] + gap * (up ? decay_full_up_ : decay_full_down_);
  }

  if (state_.landed) {
    const Eigen::Matrix3d R_WB = state_.body.q_WB.toRotationMatrix();
    const double lift_N = (R_WB * wrench(state_.body, R_WB, n0).force_B).z();
    if (lift_N > model_.mass_kg * model_.gravity_m_s2) {
      state_.landed = false;
      ++status_.takeoffs;
    } else {
      state_.rotor_speed_rad_s = n1;  // held at rest by the ground
      return;
    }
  }

  const double h = h_;
  state_.body = rk4_step(state_.body, h, [&](double tau, const RigidBodyState& x) {
    // rk4_step passes tau = 0, h/2, h exactly.
    const RotorVector& n = tau == 0.0 ? n0 : (tau < h ? n_mid : n1);
    return rate(x, n);
  });
  state_.rotor_speed_rad_s = n1;

  if (state_.body.p_W.z() < 0.0) {
    state_.body.p_W.z() = 0.0;
    if (state_.body.v_W.z() < 0.0) {  // touchdown: the kinematic constraint of the class comment
      state_.body.v_W.setZero();
      state_.body.w_B.setZero();
      state_.body.q_WB = levelled(state_.body.q_WB);
      state_.landed = true;
      ++status_.touchdowns;
    }
  }
}

void Plant::sample_initial(StepOutputs* outputs) {
  outputs->clear();
  apply_due_faults(outputs);
  emit_due_samples(outputs);
}

void Plant::step(std::uint64_t dt_ns, const RotorCommand& command, StepOutputs* outputs) {
  assert(command.speed_rad_s.size() == rotor_count());
  outputs->clear();
  bool invalid = false;
  for (int i = 0; i < rotor_count(); ++i) {
    const double n = command.speed_rad_s[i];
    if (!command.armed || motor_stopped_[static_cast<std::size_t>(i)]) {
      rotor_target_[i] = 0.0;
    } else if (!std::isfinite(n)) {
      invalid = true;  // documented fallback: keep this rotor's previous target
    } else {
      rotor_target_[i] = std::clamp(n, model_.rotor_speed_min_rad_s, model_.rotor_speed_max_rad_s);
    }
  }
  if (invalid) {
    ++status_.invalid_commands;
  }

  pending_ns_ += dt_ns;
  while (pending_ns_ >= substep_ns_) {
    pending_ns_ -= substep_ns_;
    if (gusts_enabled_ && time_ns_ != 0 && time_ns_ % step_ns_ == 0) {
      wind_W_ = mean_wind_W_ + gusts_.update();  // held over the base step's substeps
    }
    integrate_substep();
    time_ns_ += substep_ns_;
    ++status_.substeps;
    apply_due_faults(outputs);
    emit_due_samples(outputs);
  }
}

void Plant::apply_due_faults(StepOutputs* outputs) {
  while (next_fault_ < faults_.size() && faults_[next_fault_].time_ns <= time_ns_) {
    const ScheduledFault& f = faults_[next_fault_++];
    switch (f.kind) {
      case FaultEvent::Kind::kRotorLoss:
        thrust_fraction_[f.rotor_index] = f.thrust_fraction;
        thrust_gain_[static_cast<std::size_t>(f.rotor_index)] =
            f.thrust_fraction *
            model_.rotors[static_cast<std::size_t>(f.rotor_index)].force_constant;
        break;
      case FaultEvent::Kind::kMotorStop:
        motor_stopped_[static_cast<std::size_t>(f.rotor_index)] = true;
        rotor_target_[f.rotor_index] = 0.0;
        break;
      case FaultEvent::Kind::kPoseDropoutBegin:
        ++pose_dropouts_active_;
        break;
      case FaultEvent::Kind::kPoseDropoutEnd:
        --pose_dropouts_active_;
        break;
      case FaultEvent::Kind::kImuSpike:
        break;  // scheduled in spikes_
    }
    outputs->faults.push_back({time_ns_, f.kind, f.rotor_index, f.thrust_fraction});
  }
}

void Plant::emit_due_samples(StepOutputs* outputs) {
  const bool imu_due = time_ns_ % imu_period_ns_ == 0;
  const bool truth_due = time_ns_ % ground_truth_period_ns_ == 0;
  if (imu_due || truth_due) {
    // One wrench serves both: f_B = non-gravitational force / m, a_W = R f_B - g z_W.
    const Eigen::Matrix3d R_WB = state_.body.q_WB.toRotationMatrix();
    const Eigen::Vector3d gravity_W(0.0, 0.0, model_.gravity_m_s2);
    Eigen::Vector3d f_B = R_WB.transpose() * gravity_W;  // landed: the ground carries the weight
    Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
    if (!state_.landed) {
      f_B = wrench(state_.body, R_WB, state_.rotor_speed_rad_s).force_B / model_.mass_kg;
      a_W = R_WB * f_B - gravity_W;
    }
    if (imu_due) {
      outputs->imu.push_back(sample_imu(f_B, outputs));
    }
    if (truth_due) {
      outputs->ground_truth.push_back(ground_truth(a_W));
    }
  }
  if (time_ns_ % pose_period_ns_ == 0) {
    sample_pose();
  }
  while (!pose_in_flight_.empty() && pose_in_flight_.front().delivered_ns <= time_ns_) {
    outputs->pose.push_back(pose_in_flight_.front());
    pose_in_flight_.pop_front();
  }
  if (time_ns_ % rotor_speeds_period_ns_ == 0) {
    outputs->rotor_speeds.push_back(measure_rotor_speeds());
  }
}

ImuSample Plant::sample_imu(const Eigen::Vector3d& f_B, StepOutputs* outputs) {
  ImuSample s;
  s.stamp_ns = time_ns_;
  s.w_B = state_.body.w_B + gyro_bias_B_ + gyro_sigma_ * normal3(gyro_noise_rng_, gyro_noise_);
  s.f_B = f_B + accel_bias_B_ + accel_sigma_ * normal3(accel_noise_rng_, accel_noise_);
  gyro_bias_B_ += gyro_bias_step_ * normal3(gyro_bias_rng_, gyro_bias_);
  accel_bias_B_ += accel_bias_step_ * normal3(accel_bias_rng_, accel_bias_);
  while (next_spike_ < spikes_.size() && spikes_[next_spike_].time_ns <= time_ns_) {
    const ScheduledSpike& spike = spikes_[next_spike_++];
    s.w_B += spike.gyro_B;
    s.f_B += spike.accel_B;
    ++status_.imu_spikes;
    outputs->faults.push_back({time_ns_, FaultEvent::Kind::kImuSpike, -1, 0.0});
  }
  return s;
}

void Plant::sample_pose() {
  if (pose_dropouts_active_ > 0) {
    ++status_.pose_dropped;
    return;
  }
  PoseMeasurement m;
  m.stamp_ns = time_ns_;
  m.delivered_ns = time_ns_ + pose_latency_ns_;
  m.p_W = state_.body.p_W + position_sigma_ * normal3(pose_position_rng_, pose_position_);
  if (pose_outliers_.fraction > 0.0) {
    // Four draws per pose whether or not it is an outlier: which poses are outliers does not depend on
    // their sizes. Direction uniform on the sphere.
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double pick = unit(pose_outlier_rng_), size = unit(pose_outlier_rng_);
    const double azimuth = 2.0 * kPi * unit(pose_outlier_rng_), elevation = std::asin(2.0 * unit(pose_outlier_rng_) - 1.0);
    if (pick < pose_outliers_.fraction) {
      const double d = pose_outliers_.min_m + size * (pose_outliers_.max_m - pose_outliers_.min_m);
      m.p_W += d * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                   std::sin(elevation));
      ++status_.pose_outliers;
    }
  }
  // Attitude noise: a small rotation in B, each axis N(0, sigma^2).
  const Eigen::Vector3d delta_B = attitude_sigma_rad_ * normal3(pose_attitude_rng_, pose_attitude_);
  const double angle = delta_B.norm();
  m.q_WB = state_.body.q_WB;
  if (angle > 0.0) {
    m.q_WB = (m.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(angle, delta_B / angle))).normalized();
  }
  pose_in_flight_.push_back(m);
}

GroundTruth Plant::ground_truth(const Eigen::Vector3d& a_W) const {
  GroundTruth g;
  g.stamp_ns = time_ns_;
  g.p_W = state_.body.p_W;
  g.v_W = state_.body.v_W;
  g.a_W = a_W;
  g.q_WB = state_.body.q_WB;
  g.w_B = state_.body.w_B;
  g.wind_W = wind_W_;
  g.rotor_speed_rad_s = state_.rotor_speed_rad_s;
  g.thrust_fraction = thrust_fraction_;
  g.gyro_bias_B = gyro_bias_B_;
  g.accel_bias_B = accel_bias_B_;
  g.landed = state_.landed;
  g.pose_dropout = pose_dropouts_active_ > 0;
  return g;
}

RotorSpeedMeasurement Plant::measure_rotor_speeds() const {
  RotorSpeedMeasurement m;
  m.stamp_ns = time_ns_;
  m.rotor_count = rotor_count();
  m.speed_rad_s.resize(rotor_count());
  for (int i = 0; i < kMaxRotors; ++i) {
    m.units[i] = 0;
  }
  for (int i = 0; i < rotor_count(); ++i) {
    m.units[i] = quantize_rotor_speed(state_.rotor_speed_rad_s[i], model_.rotor_speed_unit_rad_s);
    m.speed_rad_s[i] = m.units[i] * model_.rotor_speed_unit_rad_s;  // eq. 19
  }
  return m;
}

}  // namespace mavstack::sim
