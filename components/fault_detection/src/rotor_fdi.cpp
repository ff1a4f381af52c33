#include "mavstack/fault_detection/rotor_fdi.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mavstack::fault_detection {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNsPerS = 1e9;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("RotorFdiConfig: " + what);
}

double seconds(std::uint64_t ns) { return static_cast<double>(ns) / kNsPerS; }

std::uint64_t nanoseconds(double s) { return static_cast<std::uint64_t>(std::llround(s * kNsPerS)); }

bool finite(double x) { return std::isfinite(x); }

}  // namespace

void RotorFdi::Filter::reset_to(const Channels& x) {
  // Steady state for a constant input (the DC gain is 1): no start-up transient.
  z2 = (b2 - a2) * x;
  z1 = (b1 - a1) * x + z2;
}

RotorFdi::Channels RotorFdi::Filter::step(const Channels& x) {
  const Channels y = b0 * x + z1;
  z1 = b1 * x - a1 * y + z2;
  z2 = b2 * x - a2 * y;
  return y;
}

RotorFdi::RotorFdi(const allocation::Allocator& allocator, const vehicle::VehicleDescription& vehicle,
                   const RotorFdiConfig& config)
    : config_(config), rotor_count_(allocator.rotor_count()) {
  const RotorFdiConfig& c = config;
  require(c.imu_period_s > 0.0 && finite(c.imu_period_s), "imu_period_s must be > 0");
  require(c.filter_cutoff_hz > 0.0 && c.filter_cutoff_hz < 0.4 / c.imu_period_s,
          "filter_cutoff_hz must be in (0, 0.4 / imu_period_s)");
  require(c.loss_threshold > 0.0 && c.loss_threshold <= 1.0, "loss_threshold must be in (0, 1]");
  require(c.loss_persistence_s >= 0.0 && c.loss_persistence_s < 10.0, "loss_persistence_s must be in [0, 10)");
  require(c.min_signature_sigma > 0.0 && finite(c.min_signature_sigma), "min_signature_sigma must be > 0");
  require(c.min_explained >= 0.0 && c.min_explained < 1.0, "min_explained must be in [0, 1)");
  require(c.gyro_noise_density > 0.0 && finite(c.gyro_noise_density), "gyro_noise_density must be > 0");
  require(c.accel_noise_density > 0.0 && finite(c.accel_noise_density), "accel_noise_density must be > 0");
  require(c.model_error_fraction >= 0.0 && finite(c.model_error_fraction), "model_error_fraction must be >= 0");
  require(c.bias_time_constant_s >= 0.0 && finite(c.bias_time_constant_s), "bias_time_constant_s must be >= 0");
  require(c.min_thrust_fraction >= 0.0 && c.min_thrust_fraction < 1.0, "min_thrust_fraction must be in [0, 1)");
  require(c.settle_time_s >= 0.0 && c.settle_time_s < 10.0, "settle_time_s must be in [0, 10)");
  require(c.max_imu_gap_s > c.imu_period_s && c.max_imu_gap_s < 10.0,
          "max_imu_gap_s must be in (imu_period_s, 10)");
  require(c.speeds_timeout_s > 0.0 && c.speeds_timeout_s < 10.0, "speeds_timeout_s must be in (0, 10)");
  require(c.stop_threshold > 0.0 && c.stop_threshold < 1.0, "stop_threshold must be in (0, 1)");
  require(c.stop_persistence_s >= 0.0 && c.stop_persistence_s < 10.0, "stop_persistence_s must be in [0, 10)");
  require(c.stop_min_expected_rad_s > 0.0 && finite(c.stop_min_expected_rad_s),
          "stop_min_expected_rad_s must be > 0");
  require(c.command_timeout_s > 0.0 && c.command_timeout_s < 10.0, "command_timeout_s must be in (0, 10)");
  require(vehicle.motor_time_constant_up_s > 0.0 && vehicle.motor_time_constant_down_s > 0.0,
          "the vehicle's motor time constants must be > 0");

  const allocation::AllocatorParameters& p = allocator.parameters();
  ka_ = p.k.asDiagonal() * allocator.allocation_matrix();
  speed_max_ = p.rotor_speed_max_rad_s;
  hover_thrust_ = p.hover_thrust_m_s2;
  tau_up_ = vehicle.motor_time_constant_up_s;
  tau_down_ = vehicle.motor_time_constant_down_s;

  // Euler: I dw/dt = tau - w x I w; for a diagonal I each axis gains c_x w_y w_z (and cyclic).
  // A lumped vehicle (Sec. III-D) has no inertia (NaN): the term is left out.
  const Eigen::Vector3d i_diag = vehicle.inertia_kgm2.diagonal();
  if (i_diag.allFinite() && (i_diag.array() > 0.0).all()) {
    gyroscopic_ << (i_diag.y() - i_diag.z()) / i_diag.x(), (i_diag.z() - i_diag.x()) / i_diag.y(),
        (i_diag.x() - i_diag.y()) / i_diag.z();
  } else {
    gyroscopic_.setZero();
  }

  const double k = std::tan(kPi * c.filter_cutoff_hz * c.imu_period_s);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  filter_.b0 = k * k * norm;
  filter_.b1 = 2.0 * filter_.b0;
  filter_.b2 = filter_.b0;
  filter_.a1 = 2.0 * (k * k - 1.0) * norm;
  filter_.a2 = (1.0 - std::sqrt(2.0) * k + k * k) * norm;

  // Noise of the filtered residual from the impulse response h of the filter: the backward
  // difference of white gyro noise (std N / sqrt(Ts)) gives var = (std / Ts)^2 sum (h_k - h_k-1)^2,
  // the half-sample average of the accelerometer var = std^2 sum ((h_k + h_k-1) / 2)^2.
  double sum_diff = 0.0, sum_mean = 0.0, h_prev = 0.0;
  {
    Filter f = filter_;
    f.reset_to(Channels::Zero());
    Channels impulse = Channels::Zero();
    impulse(0) = 1.0;
    const int samples = static_cast<int>(std::ceil(20.0 / (c.filter_cutoff_hz * c.imu_period_s)));
    for (int i = 0; i < samples; ++i) {
      const double h = f.step(impulse)(0);
      impulse(0) = 0.0;
      sum_diff += (h - h_prev) * (h - h_prev);
      sum_mean += 0.25 * (h + h_prev) * (h + h_prev);
      h_prev = h;
    }
  }
  const double ts = c.imu_period_s;
  const double gyro_std = c.gyro_noise_density / std::sqrt(ts);
  const double accel_std = c.accel_noise_density / std::sqrt(ts);
  Eigen::Vector4d noise;
  noise.head<3>().setConstant(gyro_std / ts * std::sqrt(sum_diff));
  noise(3) = accel_std * std::sqrt(sum_mean);
  // Model error: a fraction of one rotor's largest effect per axis at hover, n_h^2 = g / (k_T N)
  // (A's thrust row is all ones, Eq. 15).
  const double n_hover_squared = p.hover_thrust_m_s2 / (p.k(3) * rotor_count_);
  const Eigen::Vector4d one_rotor = ka_.cwiseAbs().rowwise().maxCoeff() * n_hover_squared;
  const Eigen::Vector4d model = c.model_error_fraction * one_rotor;
  sigma_ = (noise.cwiseAbs2() + model.cwiseAbs2()).cwiseSqrt();
  weight_ = sigma_.cwiseAbs2().cwiseInverse();

  failed_.assign(static_cast<std::size_t>(rotor_count_), false);
  detections_.reserve(static_cast<std::size_t>(rotor_count_));
  command_ = RotorVector::Zero(rotor_count_);
  expected_ = RotorVector::Zero(rotor_count_);
  speeds_squared_ = RotorVector::Zero(rotor_count_);
  deficit_ = RotorVector::Zero(rotor_count_);
  n2_prev_ = RotorVector::Zero(rotor_count_);
  loss_.phi = RotorVector::Zero(rotor_count_);
  loss_.signature_sigma = RotorVector::Zero(rotor_count_);
  // Failures the allocator already knows (vehicle file) start latched, without a detection.
  for (int i = 0; i < rotor_count_; ++i) {
    failed_[static_cast<std::size_t>(i)] = allocator.failed_rotors()[static_cast<std::size_t>(i)];
  }
  restart_filters();
}

void RotorFdi::reset() {
  std::fill(failed_.begin(), failed_.end(), false);
  detections_.clear();
  imu_gate_.reset();
  speeds_gate_.reset();
  command_gate_.reset();
  nominal_ = NominalStatistics();
  deficit_.setZero();
  deficit_active_.fill(false);
  loss_.bias.setZero();
  bias_per_thrust_.setZero();
  bias_started_ = false;
  restart_filters();
}

void RotorFdi::restart_filters() {
  restart_ = true;
  candidate_ = -1;
  loss_.residual.setZero();
  loss_.phi.setZero();
  loss_.signature_sigma.setZero();
  loss_.best_rotor = -1;
  loss_.explained = 0.0;
}

RotorFdiCounters RotorFdi::counters() const {
  RotorFdiCounters c = counters_;
  c.imu = imu_gate_.counters();
  c.speeds = speeds_gate_.counters();
  c.command = command_gate_.counters();
  return c;
}

bool RotorFdi::admit(SampleGate* gate, const RotorSpeedsSample& s) {
  if (s.speed_rad_s.size() != rotor_count_) {
    gate->reject(SampleVerdict::kBadSize);
    return false;
  }
  const SampleVerdict verdict = gate->check(s.stamp_ns, s.seq, s.speed_rad_s.allFinite());
  if (verdict == SampleVerdict::kNewTimeline && gate->counters().timeline_changes > 0) restart_monitors();
  return accepted(verdict);
}

// Another timeline (a restarted simulator, a clock jump): the models start over from the next
// samples; the latched failures stay.
void RotorFdi::restart_monitors() {
  have_command_ = false;
  have_expected_ = false;
  have_speeds_ = false;
  have_imu_ = false;
  deficit_.setZero();
  deficit_active_.fill(false);
  restart_filters();
}

// The motor lag, first order with tau_up while speeding up and tau_down while slowing down, solved
// exactly with the command held: n approaches its target monotonically, so the lag never switches.
void RotorFdi::advance_expected(std::uint64_t stamp_ns) {
  if (!have_expected_ || stamp_ns <= expected_stamp_ns_) return;
  const double dt = seconds(stamp_ns - expected_stamp_ns_);
  expected_stamp_ns_ = stamp_ns;
  if (!have_command_) return;
  for (int i = 0; i < rotor_count_; ++i) {
    const double target = std::clamp(command_(i), 0.0, speed_max_);
    const double tau = target > expected_(i) ? tau_up_ : tau_down_;
    expected_(i) = target + (expected_(i) - target) * std::exp(-dt / tau);
  }
}

bool RotorFdi::declare(int rotor, FaultKind kind, std::uint64_t stamp_ns, double fraction) {
  failed_[static_cast<std::size_t>(rotor)] = true;
  if (detections_.size() < detections_.capacity()) {  // always: one per rotor; never reallocates
    detections_.push_back({rotor, kind, stamp_ns, fraction});
  }
  return true;
}

bool RotorFdi::on_rotor_command(const RotorSpeedsSample& command) {
  if (!admit(&command_gate_, command)) return false;
  advance_expected(command.stamp_ns);  // the previous command acted until now
  command_ = command.speed_rad_s;
  command_stamp_ns_ = command.stamp_ns;
  have_command_ = true;
  return false;
}

bool RotorFdi::on_rotor_speeds(const RotorSpeedsSample& measured) {
  if (!admit(&speeds_gate_, measured)) return false;
  const RotorVector& n = measured.speed_rad_s;
  speeds_squared_ = n.cwiseAbs2();
  speeds_stamp_ns_ = measured.stamp_ns;
  have_speeds_ = true;

  const bool command_fresh =
      have_command_ && measured.stamp_ns >= command_stamp_ns_ &&
      measured.stamp_ns - command_stamp_ns_ <= nanoseconds(config_.command_timeout_s);
  if (!have_expected_ || !command_fresh) {
    // No model to judge by: start the lag model from what the motors do now.
    expected_ = n;
    expected_stamp_ns_ = measured.stamp_ns;
    have_expected_ = true;
    deficit_.setZero();
    deficit_active_.fill(false);
    return false;
  }
  advance_expected(measured.stamp_ns);

  const bool none_failed = std::none_of(failed_.begin(), failed_.end(), [](bool f) { return f; });
  bool declared = false;
  for (int i = 0; i < rotor_count_; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    deficit_(i) = expected_(i) >= config_.stop_min_expected_rad_s ? (expected_(i) - n(i)) / expected_(i) : 0.0;
    if (failed_[ui]) continue;
    if (none_failed && deficit_(i) > nominal_.max_speed_deficit) {
      nominal_.max_speed_deficit = deficit_(i);
      nominal_.max_deficit_stamp_ns = measured.stamp_ns;
      nominal_.max_deficit_rotor = i;
    }
    if (deficit_(i) <= config_.stop_threshold) {
      deficit_active_[ui] = false;
      continue;
    }
    if (!deficit_active_[ui]) {
      deficit_active_[ui] = true;
      deficit_since_ns_[ui] = measured.stamp_ns;
    }
    if (measured.stamp_ns - deficit_since_ns_[ui] >= nanoseconds(config_.stop_persistence_s)) {
      declared = declare(i, FaultKind::kMotorStopped, measured.stamp_ns, deficit_(i)) || declared;
    }
  }
  return declared;
}

bool RotorFdi::on_imu(const ImuSample& imu) {
  const SampleVerdict verdict = imu_gate_.check(imu.stamp_ns, imu.seq, imu.w_B.allFinite() && imu.f_B.allFinite());
  if (!accepted(verdict)) return false;
  if (verdict == SampleVerdict::kNewTimeline && imu_gate_.counters().timeline_changes > 0) restart_monitors();
  const bool gap = have_imu_ && imu.stamp_ns - imu_stamp_ns_ > nanoseconds(config_.max_imu_gap_s);
  if (gap) ++counters_.imu_gaps;
  const double dt = have_imu_ ? seconds(imu.stamp_ns - imu_stamp_ns_) : 0.0;
  const Eigen::Vector3d w_prev_B = w_prev_B_;
  const double f_z_prev = f_z_prev_;
  const bool had_imu = have_imu_;
  imu_stamp_ns_ = imu.stamp_ns;
  w_prev_B_ = imu.w_B;
  f_z_prev_ = imu.f_B.z();
  have_imu_ = true;

  const bool speeds_fresh = have_speeds_ && imu.stamp_ns >= speeds_stamp_ns_ &&
                            imu.stamp_ns - speeds_stamp_ns_ <= nanoseconds(config_.speeds_timeout_s);
  if (!speeds_fresh) {
    ++counters_.stale_speeds;
    restart_ = true;
    return false;
  }
  if (!had_imu || gap || restart_) {
    // (Re)start: filters at the steady state of the current inputs (dw/dt taken as 0), a settle
    // time before any decision.
    Channels x = Channels::Zero();
    x(3) = imu.f_B.z();
    x.segment<3>(4) = gyroscopic_.cwiseProduct(
        Eigen::Vector3d(imu.w_B.y() * imu.w_B.z(), imu.w_B.z() * imu.w_B.x(), imu.w_B.x() * imu.w_B.y()));
    x.segment(7, rotor_count_) = speeds_squared_;
    filter_.reset_to(x);
    n2_prev_ = speeds_squared_;
    settle_until_ns_ = imu.stamp_ns + nanoseconds(config_.settle_time_s);
    restart_ = false;
    candidate_ = -1;
    return false;
  }

  // Every channel is aligned at the half sample t - dt/2, where the backward difference of the
  // gyro is the derivative: the accelerometer, the gyroscopic term and n^2 are averaged over the
  // two samples.
  Channels x = Channels::Zero();
  x.head<3>() = (imu.w_B - w_prev_B) / dt;
  x(3) = 0.5 * (imu.f_B.z() + f_z_prev);
  const Eigen::Vector3d w_mid = 0.5 * (imu.w_B + w_prev_B);
  x.segment<3>(4) = gyroscopic_.cwiseProduct(
      Eigen::Vector3d(w_mid.y() * w_mid.z(), w_mid.z() * w_mid.x(), w_mid.x() * w_mid.y()));
  x.segment(7, rotor_count_) = 0.5 * (speeds_squared_ + n2_prev_);
  n2_prev_ = speeds_squared_;
  const Channels y = filter_.step(x);

  // (18): u_predicted = diag(k) A n^2 over the rotors still working, plus the gyroscopic term; each
  // rotor's filtered column is the signature of its loss.
  Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors> s(4, rotor_count_);
  Eigen::Vector4d u_measured, u_predicted;
  u_measured << y(0), y(1), y(2), y(3);
  u_predicted << y(4), y(5), y(6), 0.0;
  for (int i = 0; i < rotor_count_; ++i) {
    s.col(i) = -ka_.col(i) * y(7 + i);
    if (!failed_[static_cast<std::size_t>(i)]) u_predicted -= s.col(i);
  }
  const Eigen::Vector4d raw = u_measured - u_predicted;
  // Slow model errors (a centre-of-mass offset's torque, a k_T error) scale with the thrust: the
  // bias is tracked as a fraction of the predicted T.
  const double thrust = std::max(u_predicted(3), 1e-3 * hover_thrust_);
  loss_.bias = bias_per_thrust_ * thrust;
  const Eigen::Vector4d r = raw - loss_.bias;

  // Weighted least squares per rotor: phi_i = s_i' W r / s_i' W s_i, with standard deviation
  // 1 / |s_i|_W; the explained energy (s_i' W r)^2 / s_i' W s_i picks the rotor. A loss has phi > 0.
  const double energy = r.dot(weight_.cwiseProduct(r));
  int best = -1;
  double best_explained = 0.0, max_phi = 0.0;
  int max_phi_rotor = -1;
  for (int i = 0; i < rotor_count_; ++i) {
    loss_.phi(i) = 0.0;
    const Eigen::Vector4d ws = weight_.cwiseProduct(s.col(i));
    const double ss = s.col(i).dot(ws);
    loss_.signature_sigma(i) = std::sqrt(ss);
    if (failed_[static_cast<std::size_t>(i)] || loss_.signature_sigma(i) < config_.min_signature_sigma) continue;
    const double sr = r.dot(ws);
    loss_.phi(i) = sr / ss;
    if (loss_.phi(i) > max_phi) {
      max_phi = loss_.phi(i);
      max_phi_rotor = i;
    }
    const double explained = sr * sr / ss;
    if (loss_.phi(i) > 0.0 && explained > best_explained) {
      best_explained = explained;
      best = i;
    }
  }
  loss_.residual = r;
  loss_.best_rotor = best;
  loss_.explained = energy > 0.0 ? best_explained / energy : 0.0;

  const bool settled = imu.stamp_ns >= settle_until_ns_;
  const bool flying = u_predicted(3) >= config_.min_thrust_fraction * hover_thrust_;
  // The bias follows slow model errors in flight while nothing looks like a loss, and over the first
  // settle time unconditionally (the FDI starts on a healthy vehicle): a running mean until it is
  // as long as the time constant, then exponential.
  const bool learning_start = !bias_started_ || imu.stamp_ns < bias_start_ns_ + nanoseconds(config_.settle_time_s);
  if (config_.bias_time_constant_s > 0.0 && flying &&
      (learning_start || max_phi < 0.5 * config_.loss_threshold)) {
    if (!bias_started_) {
      bias_started_ = true;
      bias_start_ns_ = imu.stamp_ns;
    }
    const double window = std::min(config_.bias_time_constant_s, seconds(imu.stamp_ns - bias_start_ns_) + dt);
    bias_per_thrust_ += std::min(1.0, dt / window) * (raw / thrust - bias_per_thrust_);
  }
  if (!settled || !flying) {
    candidate_ = -1;
    return false;
  }

  const bool none_failed = std::none_of(failed_.begin(), failed_.end(), [](bool f) { return f; });
  if (none_failed && max_phi > nominal_.max_loss_fraction) {
    nominal_.max_loss_fraction = max_phi;
    nominal_.max_loss_stamp_ns = imu.stamp_ns;
    nominal_.max_loss_rotor = max_phi_rotor;
  }

  const bool candidate = best >= 0 && loss_.phi(best) > config_.loss_threshold &&
                         loss_.explained >= config_.min_explained;
  if (!candidate) {
    candidate_ = -1;
    return false;
  }
  if (best != candidate_) {
    candidate_ = best;
    candidate_since_ns_ = imu.stamp_ns;
  }
  if (imu.stamp_ns - candidate_since_ns_ < nanoseconds(config_.loss_persistence_s)) return false;
  candidate_ = -1;
  return declare(best, FaultKind::kThrustLost, imu.stamp_ns, loss_.phi(best));
}

}  // namespace mavstack::fault_detection
