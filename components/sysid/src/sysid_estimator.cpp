#include "mavstack/sysid/sysid_estimator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mavstack::sysid {
namespace {

void require(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument("SysidEstimator: " + what);
}

bool positive(double x) { return std::isfinite(x) && x > 0.0; }
bool non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

void validate(const SysidOptions& o) {
  require(non_negative(o.rest_duration_s), "rest_duration_s must be >= 0");
  require(positive(o.gyro_noise_sigma) && positive(o.accel_noise_sigma), "noise sigmas must be > 0");
  require(non_negative(o.min_rotor_speed_rad_s), "min_rotor_speed_rad_s must be >= 0");
  require(non_negative(o.unmodeled_accel_density), "unmodeled_accel_density must be >= 0");
  require(o.initial_k_w.allFinite(), "initial_k_w must be finite");
  require(o.initial_k_w_sigma.allFinite() && (o.initial_k_w_sigma.array() > 0.0).all(),
          "initial_k_w_sigma must be > 0");
  require(positive(o.max_gap_s) && positive(o.trace_period_s), "max_gap_s and trace_period_s must be > 0");
  require(o.convergence_tolerance > 0.0 && o.convergence_tolerance < 1.0, "convergence_tolerance must be in (0, 1)");
}

RateAxisEkf make_axis(const Eigen::Matrix<double, 4, Eigen::Dynamic>& a, int axis, double speed_sigma,
                      const SysidOptions& o) {
  RateAxisEkfConfig c;
  c.gyro_sigma = o.gyro_noise_sigma;
  c.speed_sigma = speed_sigma;
  c.unmodeled_accel_density = o.unmodeled_accel_density;
  c.initial_k = o.initial_k_w[axis];
  c.initial_k_sigma = o.initial_k_w_sigma[axis];
  return RateAxisEkf(a.row(axis), c);
}

ThrustEstimatorConfig thrust_config(double speed_sigma, const SysidOptions& o) {
  ThrustEstimatorConfig c;
  c.accel_sigma = o.accel_noise_sigma;
  c.speed_sigma = speed_sigma;
  c.estimate_accel_bias = o.estimate_accel_bias;
  return c;
}

const Eigen::Matrix<double, 4, Eigen::Dynamic>& checked(const Eigen::Matrix<double, 4, Eigen::Dynamic>& a,
                                                         double speed_sigma, const SysidOptions& o) {
  require(a.cols() >= 1 && a.cols() <= kMaxRotors && a.allFinite(), "A must be 4 x 1..8 and finite");
  require(positive(speed_sigma), "speed_sigma must be > 0");
  validate(o);
  return a;
}
}  // namespace

SysidEstimator::SysidEstimator(const Eigen::Matrix<double, 4, Eigen::Dynamic>& allocation_matrix,
                               double speed_sigma, const SysidOptions& options)
    : a_(checked(allocation_matrix, speed_sigma, options)),
      options_(options),
      rate_ekfs_{make_axis(a_, 0, speed_sigma, options), make_axis(a_, 1, speed_sigma, options),
                 make_axis(a_, 2, speed_sigma, options)},
      thrust_(thrust_config(speed_sigma, options)) {}

void SysidEstimator::add(const SysidSample& sample) {
  if (sample.speeds_rad_s.size() != a_.cols() || !sample.speeds_rad_s.allFinite() || !sample.w_B.allFinite() ||
      !sample.f_B.allFinite() || (have_first_ && sample.stamp_ns <= last_ns_)) {
    ++skipped_;
    return;
  }
  if (!have_first_) {
    have_first_ = true;
    first_ns_ = sample.stamp_ns;
  }
  last_ns_ = sample.stamp_ns;
  const double since_first_s = static_cast<double>(sample.stamp_ns - first_ns_) * 1e-9;
  if (!estimating_) {
    if (since_first_s < options_.rest_duration_s) {
      gyro_sum_ += sample.w_B;  // at rest the gyro reads its bias (plus white noise)
      ++rest_samples_;
      return;
    }
    estimating_ = true;
    start_ns_ = sample.stamp_ns;
    gyro_bias_ = rest_samples_ > 0 ? Eigen::Vector3d(gyro_sum_ / static_cast<double>(rest_samples_))
                                   : Eigen::Vector3d::Zero();
  }
  if (sample.speeds_rad_s.minCoeff() < options_.min_rotor_speed_rad_s) {
    have_previous_ = false;  // e.g. idling on the ground: the IMU does not see the rotors
    ++skipped_;
    return;
  }
  const Eigen::Vector3d w = sample.w_B - gyro_bias_;
  const double dt_s = have_previous_ ? static_cast<double>(sample.stamp_ns - previous_ns_) * 1e-9 : 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    RateAxisEkf& ekf = rate_ekfs_[static_cast<std::size_t>(axis)];
    if (!have_previous_ || dt_s > options_.max_gap_s || !ekf.initialized()) {
      ekf.initialize(w[axis]);  // keeps k and its variance
    } else {
      ekf.step(dt_s, previous_speeds_, sample.speeds_rad_s, w[axis]);
    }
  }
  thrust_.add(sample.f_B.z(), sample.speeds_rad_s);
  have_previous_ = true;
  previous_ns_ = sample.stamp_ns;
  previous_speeds_ = sample.speeds_rad_s;
  ++used_;

  const double t_s = static_cast<double>(sample.stamp_ns - start_ns_) * 1e-9;
  if (last_trace_s_ < 0.0 || t_s - last_trace_s_ >= options_.trace_period_s - 1e-9) {
    push_trace(t_s);
  }
}

void SysidEstimator::push_trace(double t_s) {
  TracePoint p;
  p.t_s = t_s;
  for (int axis = 0; axis < 3; ++axis) {
    p.k[axis] = rate_ekfs_[static_cast<std::size_t>(axis)].k();
    p.sigma[axis] = rate_ekfs_[static_cast<std::size_t>(axis)].k_sigma();
  }
  const ThrustFit fit = thrust_.solve(last_k_T_);
  p.k[3] = fit.valid ? fit.k_T : std::nan("");
  p.sigma[3] = fit.valid ? fit.k_T_sigma : std::nan("");
  if (fit.valid) last_k_T_ = fit.k_T;
  trace_.push_back(p);
  last_trace_s_ = t_s;
}

SysidResult SysidEstimator::result() const {
  SysidResult r;
  r.gyro_bias_B = gyro_bias_;
  r.samples_used = used_;
  r.samples_skipped = skipped_;
  r.estimation_duration_s = estimating_ ? static_cast<double>(last_ns_ - start_ns_) * 1e-9 : 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const RateAxisEkf& ekf = rate_ekfs_[static_cast<std::size_t>(axis)];
    Estimate& e = r.k[static_cast<std::size_t>(axis)];
    e.valid = ekf.initialized() && used_ > 1;
    e.value = ekf.k();
    e.sigma = ekf.k_sigma();
  }
  const ThrustFit fit = thrust_.solve(last_k_T_);
  r.k[3].valid = fit.valid;
  r.k[3].value = fit.k_T;
  r.k[3].sigma = fit.k_T_sigma;
  r.accel_bias_z = fit.accel_bias;
  r.accel_bias_z_sigma = fit.accel_bias_sigma;
  r.thrust_chi2_per_dof = fit.chi2_per_dof;

  std::vector<double> times, values;
  times.reserve(trace_.size() + 1);
  values.reserve(trace_.size() + 1);
  for (int i = 0; i < 4; ++i) {
    Estimate& e = r.k[static_cast<std::size_t>(i)];
    if (!e.valid) continue;
    times.clear();
    values.clear();
    for (const TracePoint& p : trace_) {
      times.push_back(p.t_s);
      values.push_back(p.k[i]);
    }
    times.push_back(r.estimation_duration_s);
    values.push_back(e.value);
    e.convergence_time_s = convergence_time(times, values, e.value, options_.convergence_tolerance);
  }
  return r;
}

double convergence_time(const std::vector<double>& times, const std::vector<double>& values,
                        double final_value, double tolerance) {
  const double band = tolerance * std::abs(final_value);
  double t = std::nan("");
  for (std::size_t i = times.size(); i-- > 0;) {
    if (!(std::abs(values[i] - final_value) <= band)) break;  // NaN counts as outside
    t = times[i];
  }
  return t;
}

void SamplePairer::add_rotor_speeds(std::uint64_t stamp_ns, const RotorVector& speeds_rad_s) {
  have_speeds_ = true;
  speeds_ns_ = stamp_ns;
  speeds_ = speeds_rad_s;
}

std::optional<SysidSample> SamplePairer::add_imu(std::uint64_t stamp_ns, const Eigen::Vector3d& w_B,
                                                 const Eigen::Vector3d& f_B) const {
  if (!have_speeds_) return std::nullopt;
  const std::uint64_t age = stamp_ns > speeds_ns_ ? stamp_ns - speeds_ns_ : speeds_ns_ - stamp_ns;
  if (age > max_age_ns_) return std::nullopt;
  SysidSample s;
  s.stamp_ns = stamp_ns;
  s.w_B = w_B;
  s.f_B = f_B;
  s.speeds_rad_s = speeds_;
  return s;
}

}  // namespace mavstack::sysid
