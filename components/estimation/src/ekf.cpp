#include "mavstack/estimation/ekf.hpp"

#include "mavstack/common/imu_spike_filter.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mavstack::estimation {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

constexpr double kNsToS = 1e-9;
constexpr double kPi = 3.14159265358979323846;
constexpr int kPoseCapacity = 64;    // accepted poses kept for re-application (3 s at 20 Hz)
constexpr int kPendingCapacity = 8;  // poses waiting for the IMU to reach their stamp

Matrix3d skew(const Vector3d& v) {
  Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// Exp: rotation vector -> unit quaternion (first order below 1e-8 rad, where it is exact to
// double precision).
Quaterniond exp_quat(const Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-8) {
    return Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z()).normalized();
  }
  return Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

// Log: unit quaternion -> rotation vector in (-pi, pi]; q and -q give the same result, so a yaw
// crossing +-pi never makes the residual jump by 2 pi.
Vector3d log_quat(const Quaterniond& q_in) {
  const Quaterniond q = q_in.w() < 0.0 ? Quaterniond(-q_in.coeffs()) : q_in;
  const double n = q.vec().norm();
  if (n < 1e-12) {
    return 2.0 * q.vec();
  }
  return (2.0 * std::atan2(n, q.w()) / n) * q.vec();
}

Quaterniond quat_from_rpy_deg(const Vector3d& rpy_deg) {
  const Vector3d r = rpy_deg * kPi / 180.0;
  return Quaterniond(Eigen::AngleAxisd(r.z(), Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(r.y(), Vector3d::UnitY()) *
                     Eigen::AngleAxisd(r.x(), Vector3d::UnitX()));
}

bool finite(const ImuInput& u) { return u.w_B.allFinite() && u.f_B.allFinite(); }

ImuInput lerp(const ImuInput& a, const ImuInput& b, std::uint64_t stamp_ns) {
  const double s = static_cast<double>(stamp_ns - a.stamp_ns) /
                   static_cast<double>(b.stamp_ns - a.stamp_ns);
  ImuInput u;
  u.stamp_ns = stamp_ns;
  u.w_B = a.w_B + s * (b.w_B - a.w_B);
  u.f_B = a.f_B + s * (b.f_B - a.f_B);
  return u;
}

// Nominal state (Eq. 1) plus the optional sensor calibration.
struct Nominal {
  Vector3d p_W{Vector3d::Zero()};
  Vector3d v_W{Vector3d::Zero()};
  Quaterniond q_WB{Quaterniond::Identity()};
  Vector3d b_w{Vector3d::Zero()};
  Vector3d b_a{Vector3d::Zero()};
  double scale{1.0};
  Vector3d p_BS{Vector3d::Zero()};
  Quaterniond q_BS{Quaterniond::Identity()};
};

struct StoredPose {
  PoseInput pose;
  Matrix6d R;
};

}  // namespace

class PoseImuEkf::Impl {
 public:
  virtual ~Impl() = default;
  virtual const StateEstimate& add_imu(const ImuInput& imu) = 0;
  virtual PoseResult add_pose(const PoseInput& pose) = 0;
  virtual void reset() = 0;
  virtual Eigen::Matrix<double, kCoreDim, kCoreDim> core_covariance() const = 0;
  virtual Eigen::Matrix<double, 7, 1> calibration_variance() const = 0;
  virtual int error_dim() const = 0;
  virtual SampleVerdict last_imu_verdict() const = 0;

  StateEstimate estimate_;
  std::uint64_t last_pose_seq_{0};  // of the previous numbered pose (0: none since the start or a reset)
  EkfStatistics stats_;
};

namespace {

// The filter for an error state of N = 15 (core) or 22 (with calibration) dimensions, fixed at
// compile time so every matrix is fixed-size and nothing allocates after construction.
template <int N>
class Filter final : public PoseImuEkf::Impl {
  static_assert(N == kCoreDim || N == kCalibratedDim);
  static constexpr bool kCalibrated = N == kCalibratedDim;
  using MatrixN = Eigen::Matrix<double, N, N>;
  using MatrixH = Eigen::Matrix<double, 6, N>;
  using MatrixK = Eigen::Matrix<double, N, 6>;

  // One IMU step: the sample and the state + covariance after it (and after every pose with a
  // stamp at or before it). The ring of these is the delayed-pose buffer.
  struct Entry {
    ImuInput imu;
    Nominal x;
    MatrixN P;
  };

 public:
  explicit Filter(const EkfConfig& c)
      : config_(c),
        g_W_(0.0, 0.0, c.gravity_m_s2),
        ring_(static_cast<std::size_t>(
            std::max(2.0, std::ceil(c.buffer_duration_s * c.imu_rate_hz) + 1.0))) {
    const double sg = c.imu.gyro_noise_density, sa = c.imu.accel_noise_density;
    const double sbw = c.imu.gyro_random_walk, sba = c.imu.accel_random_walk;
    q_gyro_ = sg * sg;
    q_accel_ = sa * sa;
    q_gyro_bias_ = sbw * sbw;
    q_accel_bias_ = sba * sba;
    R_default_.setZero();
    R_default_.topLeftCorner<3, 3>().diagonal().setConstant(c.pose.position_sigma_m *
                                                            c.pose.position_sigma_m);
    R_default_.bottomRightCorner<3, 3>().diagonal().setConstant(c.pose.attitude_sigma_rad *
                                                                c.pose.attitude_sigma_rad);
    q_BS0_ = quat_from_rpy_deg(c.calibration.initial_rpy_BS_deg);
    start_over();
  }

  int error_dim() const override { return N; }
  SampleVerdict last_imu_verdict() const override { return last_verdict_; }

  void reset() override {
    ++stats_.resets;
    const std::uint64_t stamp = count_ > 0 ? latest().imu.stamp_ns : 0;
    start_over();
    // The history goes too: a sample from the far future kept here would make every later one "backwards".
    clear_history();
    estimate_ = StateEstimate{};
    estimate_.stamp_ns = stamp;
    reset_pending_ = true;
  }

  const StateEstimate& add_imu(const ImuInput& raw) override {
    last_verdict_ = imu_gate_.check(raw.stamp_ns, raw.seq, finite(raw));
    if (last_verdict_ == SampleVerdict::kNewTimeline) {
      ++stats_.timeline_restarts;  // the plant's clock restarted: nothing buffered belongs to the new one
      start_over();
      clear_history();
      reset_pending_ = true;
    } else if (mavstack::accepted(last_verdict_) && count_ > 0 && raw.stamp_ns <= latest().imu.stamp_ns) {
      last_verdict_ = imu_gate_.reject(SampleVerdict::kReordered);  // the gate's invariant, kept explicit
    }
    stats_.imu_gate = imu_gate_.counters();
    if (!mavstack::accepted(last_verdict_)) {
      stats_.imu_rejected = stats_.imu_gate.rejected();  // the previous estimate stands
      return estimate_;
    }
    ++stats_.imu_samples;
    // A spike (one glitched sample) is flown as the previous sample: propagated through, it would leave
    // an attitude and velocity error the poses take seconds to pull back.
    ImuInput imu = raw;
    if (spike_filter_.filter(&imu.w_B, &imu.f_B)) stats_.imu_spikes = spike_filter_.spikes();
    if (!initialized_) {
      Entry& e = push();
      e.imu = imu;
      accumulate_init(imu);
      try_initialize();
    } else {
      const Entry& prev = latest();
      const std::uint64_t dt_ns = imu.stamp_ns - prev.imu.stamp_ns;
      const bool gap = dt_ns > max_gap_ns();
      if (gap) ++stats_.imu_gaps;
      const ImuInput start = gap ? imu : prev.imu;  // after a gap only the new sample is trusted
      const std::size_t prev_slot = slot(count_ - 1);
      Entry& e = push();
      e.imu = imu;
      e.x = ring_[prev_slot].x;
      e.P = ring_[prev_slot].P;
      propagate(start, imu, dt_ns, &e.x, &e.P);
    }
    fuse_due_pending();
    refresh_estimate(true);
    return estimate_;
  }

  PoseResult add_pose(const PoseInput& pose_in) override {
    PoseInput pose = pose_in;
    Matrix6d R = R_default_;
    if (!pose.p_W.allFinite() || !pose.q_WS.coeffs().allFinite() || pose.q_WS.norm() < 0.5 ||
        (pose.has_covariance && !valid_covariance(pose.covariance))) {
      ++stats_.poses_invalid;
      return PoseResult::kInvalid;
    }
    pose.q_WS.normalize();
    if (pose.has_covariance) R = 0.5 * (pose.covariance + pose.covariance.transpose());
    if (!initialized_) {
      return add_init_pose(pose);
    }
    const std::uint64_t now = latest().imu.stamp_ns;
    if (pose.stamp_ns > now) {
      if (pose.stamp_ns - now > future_ns()) {
        ++stats_.poses_future;
        return PoseResult::kFuture;
      }
      queue_pending(pose);
      return PoseResult::kQueued;
    }
    if (pose.stamp_ns < oldest_valid_stamp()) {
      ++stats_.poses_too_old;
      return PoseResult::kTooOld;
    }
    const PoseResult result = fuse_at_stamp(pose, R);
    refresh_estimate(false);
    return result;
  }

  Eigen::Matrix<double, kCoreDim, kCoreDim> core_covariance() const override {
    if (count_ == 0 || !initialized_) return Eigen::Matrix<double, kCoreDim, kCoreDim>::Zero();
    return latest().P.template topLeftCorner<kCoreDim, kCoreDim>();
  }

  Eigen::Matrix<double, 7, 1> calibration_variance() const override {
    Eigen::Matrix<double, 7, 1> v = Eigen::Matrix<double, 7, 1>::Zero();
    if constexpr (kCalibrated) {
      if (count_ > 0 && initialized_) v = latest().P.diagonal().template tail<7>();
    }
    return v;
  }

 private:
  // ---- ring buffer (logical index 0 = oldest, count_ - 1 = latest) ----
  std::size_t slot(std::size_t i) const { return (start_ + i) % ring_.size(); }
  Entry& entry(std::size_t i) { return ring_[slot(i)]; }
  const Entry& latest() const { return ring_[slot(count_ - 1)]; }
  Entry& push() {
    if (count_ < ring_.size()) {
      ++count_;
    } else {
      start_ = (start_ + 1) % ring_.size();
    }
    return entry(count_ - 1);
  }
  std::uint64_t oldest_valid_stamp() const {
    return std::max(ring_[slot(0)].imu.stamp_ns, init_stamp_ns_);
  }
  // Largest logical index whose stamp is <= stamp (the caller ensures one exists).
  std::size_t index_at_or_before(std::uint64_t stamp) {
    std::size_t lo = 0, hi = count_ - 1;
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      if (entry(mid).imu.stamp_ns <= stamp) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  std::uint64_t max_gap_ns() const {
    return static_cast<std::uint64_t>(std::llround(config_.max_imu_gap_s * 1e9));
  }
  std::uint64_t future_ns() const {
    return static_cast<std::uint64_t>(std::llround(config_.future_tolerance_s * 1e9));
  }
  // The IMU sample that starts interval (i - 1, i]: after a gap only sample i is used.
  ImuInput interval_start(std::size_t i) {
    const ImuInput& b = entry(i).imu;
    const ImuInput& a = entry(i - 1).imu;
    return b.stamp_ns - a.stamp_ns > max_gap_ns() ? b : a;
  }

  static bool valid_covariance(const Matrix6d& C) {
    if (!C.allFinite() || !C.isApprox(C.transpose(), 1e-9)) return false;
    const Eigen::LLT<Matrix6d> llt(C);
    return llt.info() == Eigen::Success;
  }

  // ---- propagation (Sec. II-A): trapezoidal in the two IMU samples bounding the interval ----
  void propagate(const ImuInput& a, const ImuInput& b, std::uint64_t dt_ns, Nominal* x,
                 MatrixN* P) const {
    const double dt = static_cast<double>(dt_ns) * kNsToS;
    const Vector3d w = 0.5 * (a.w_B + b.w_B) - x->b_w;
    const Vector3d f_a = a.f_B - x->b_a, f_b = b.f_B - x->b_a;
    const Vector3d f = 0.5 * (f_a + f_b);
    const Matrix3d R0 = x->q_WB.toRotationMatrix();
    const Quaterniond dq = exp_quat(w * dt);
    x->q_WB = (x->q_WB * dq).normalized();
    const Matrix3d R1 = x->q_WB.toRotationMatrix();
    const Vector3d a0 = R0 * f_a - g_W_, a1 = R1 * f_b - g_W_;
    // Exact for acceleration linear in time over the step.
    x->p_W += x->v_W * dt + dt * dt * (a0 / 3.0 + a1 / 6.0);
    x->v_W += 0.5 * dt * (a0 + a1);

    // Error-state transition, local attitude error: d(dtheta)/dt = -[w]x dtheta - db_w,
    // d(dv)/dt = -R [f]x dtheta - R db_a. Calibration states are constant.
    Eigen::Matrix<double, kCoreDim, kCoreDim> F = Eigen::Matrix<double, kCoreDim, kCoreDim>::Identity();
    const Matrix3d Rf = R0 * skew(f);
    F.template block<3, 3>(kDp, kDv).diagonal().setConstant(dt);
    F.template block<3, 3>(kDp, kDtheta) = -0.5 * dt * dt * Rf;
    F.template block<3, 3>(kDp, kDba) = -0.5 * dt * dt * R0;
    F.template block<3, 3>(kDv, kDtheta) = -dt * Rf;
    F.template block<3, 3>(kDv, kDba) = -dt * R0;
    F.template block<3, 3>(kDtheta, kDtheta) = dq.toRotationMatrix().transpose();
    F.template block<3, 3>(kDtheta, kDbw).diagonal().setConstant(-dt);

    auto Pcc = P->template topLeftCorner<kCoreDim, kCoreDim>();
    Eigen::Matrix<double, kCoreDim, kCoreDim> FP;
    FP.noalias() = F * Pcc;
    Pcc.noalias() = FP * F.transpose();
    // Discrete noise G Qc G^T dt (R R^T = I, so isotropic in W and B alike).
    Pcc.diagonal().template segment<3>(kDv).array() += q_accel_ * dt;
    Pcc.diagonal().template segment<3>(kDtheta).array() += q_gyro_ * dt;
    Pcc.diagonal().template segment<3>(kDbw).array() += q_gyro_bias_ * dt;
    Pcc.diagonal().template segment<3>(kDba).array() += q_accel_bias_ * dt;
    if constexpr (kCalibrated) {
      constexpr int kC = N - kCoreDim;
      const Eigen::Matrix<double, kCoreDim, kC> cross = P->template topRightCorner<kCoreDim, kC>();
      P->template topRightCorner<kCoreDim, kC>().noalias() = F * cross;
      P->template bottomLeftCorner<kC, kCoreDim>() = P->template topRightCorner<kCoreDim, kC>().transpose();
    }
    Pcc = 0.5 * (Pcc + Pcc.transpose()).eval();
  }

  // ---- update with one pose; gate == false re-applies an already accepted pose ----
  bool update(const PoseInput& z, const Matrix6d& Rz, bool gate, Nominal* x, MatrixN* P) {
    const Matrix3d R = x->q_WB.toRotationMatrix();
    const double lambda = kCalibrated ? x->scale : 1.0;
    const Vector3d p_BS = kCalibrated ? x->p_BS : Vector3d::Zero();
    const Quaterniond q_BS = kCalibrated ? x->q_BS : Quaterniond::Identity();
    const Vector3d p_S = x->p_W + R * p_BS;
    Vector6d r;
    r.head<3>() = z.p_W - lambda * p_S;
    r.tail<3>() = log_quat((x->q_WB * q_BS).conjugate() * z.q_WS);  // in S, local like dtheta

    MatrixH H = MatrixH::Zero();
    H.template block<3, 3>(0, kDp).diagonal().setConstant(lambda);
    H.template block<3, 3>(3, kDtheta) = q_BS.toRotationMatrix().transpose();
    if constexpr (kCalibrated) {
      H.template block<3, 3>(0, kDtheta) = -lambda * R * skew(p_BS);
      H.template block<3, 1>(0, kDscale) = p_S;
      H.template block<3, 3>(0, kDpBS) = lambda * R;
      H.template block<3, 3>(3, kDthetaBS).setIdentity();
    }
    const MatrixK PHt = *P * H.transpose();
    const Matrix6d S = H * PHt + Rz;
    const Eigen::LLT<Matrix6d> llt(S);
    if (llt.info() != Eigen::Success) return false;
    if (gate) {
      const double nis = r.dot(llt.solve(r));
      stats_.last_nis = nis;
      if (!(nis <= config_.gate_chi2)) return false;
    }
    const MatrixK K = llt.solve(PHt.transpose()).transpose();
    const Eigen::Matrix<double, N, 1> dx = K * r;

    // Joseph form: (I - K H) P (I - K H)^T + K R K^T stays symmetric positive definite.
    MatrixN IKH = MatrixN::Identity();
    IKH.noalias() -= K * H;
    MatrixN tmp;
    tmp.noalias() = IKH * *P;
    P->noalias() = tmp * IKH.transpose();
    P->noalias() += K * Rz * K.transpose();

    x->p_W += dx.template segment<3>(kDp);
    x->v_W += dx.template segment<3>(kDv);
    x->q_WB = (x->q_WB * exp_quat(dx.template segment<3>(kDtheta))).normalized();
    x->b_w += dx.template segment<3>(kDbw);
    x->b_a += dx.template segment<3>(kDba);
    // Reset of the local attitude error after injection: G = I - [dtheta / 2]x.
    reset_jacobian(kDtheta, dx.template segment<3>(kDtheta), P);
    if constexpr (kCalibrated) {
      x->scale += dx(kDscale);
      x->p_BS += dx.template segment<3>(kDpBS);
      x->q_BS = (x->q_BS * exp_quat(dx.template segment<3>(kDthetaBS))).normalized();
      reset_jacobian(kDthetaBS, dx.template segment<3>(kDthetaBS), P);
    }
    *P = 0.5 * (*P + P->transpose()).eval();
    return true;
  }

  static void reset_jacobian(int index, const Vector3d& dtheta, MatrixN* P) {
    const Matrix3d G = Matrix3d::Identity() - 0.5 * skew(dtheta);
    const Eigen::Matrix<double, 3, N> rows = G * P->template middleRows<3>(index);
    P->template middleRows<3>(index) = rows;
    const Eigen::Matrix<double, N, 3> cols = P->template middleCols<3>(index) * G.transpose();
    P->template middleCols<3>(index) = cols;
  }

  // ---- delayed fusion: restore the buffered step at or before the stamp, fuse, re-propagate
  // through the buffered IMU samples, re-applying the accepted poses that follow ----
  PoseResult fuse_at_stamp(const PoseInput& z, const Matrix6d& Rz) {
    const std::size_t k = index_at_or_before(z.stamp_ns);
    const std::size_t last = count_ - 1;
    bool done = false;
    if (entry(k).imu.stamp_ns == z.stamp_ns) {
      // Fused into the buffered state directly (the on-time case when k is the latest).
      x_ = entry(k).x;
      P_ = entry(k).P;
      if (!update(z, Rz, true, &x_, &P_)) return rejected();
      entry(k).x = x_;
      entry(k).P = P_;
      done = true;
      if (k == last) return accepted(z, Rz, false);
    } else {
      x_ = entry(k).x;
      P_ = entry(k).P;
    }
    // Stored poses strictly after t_k, in stamp order.
    int j = 0;
    while (j < poses_count_ && poses_[static_cast<std::size_t>(j)].pose.stamp_ns <=
                                   entry(k).imu.stamp_ns) {
      ++j;
    }
    for (std::size_t i = k + 1; i <= last; ++i) {
      ImuInput u = interval_start(i);
      std::uint64_t t = entry(i - 1).imu.stamp_ns;
      const ImuInput end = entry(i).imu;
      for (;;) {
        // Next pose inside (t, t_i]: a stored one or the new one.
        const bool stored_next = j < poses_count_ &&
                                 poses_[static_cast<std::size_t>(j)].pose.stamp_ns <= end.stamp_ns;
        const bool new_next = !done && z.stamp_ns <= end.stamp_ns;
        if (!stored_next && !new_next) break;
        const bool take_new =
            new_next && (!stored_next || z.stamp_ns < poses_[static_cast<std::size_t>(j)].pose.stamp_ns);
        const StoredPose* sp = take_new ? nullptr : &poses_[static_cast<std::size_t>(j)];
        const std::uint64_t s = take_new ? z.stamp_ns : sp->pose.stamp_ns;
        if (s > t && s < end.stamp_ns) {  // split the interval at the pose's stamp
          ImuInput us = end;  // after a gap the interval holds the end sample
          us.stamp_ns = s;
          if (end.stamp_ns - entry(i - 1).imu.stamp_ns <= max_gap_ns()) {
            us = lerp(entry(i - 1).imu, end, s);
          }
          propagate(u, us, s - t, &x_, &P_);
          u = us;
          t = s;
        } else if (s == end.stamp_ns && t < s) {
          propagate(u, end, s - t, &x_, &P_);
          u = end;
          t = s;
        }
        if (take_new) {
          if (!update(z, Rz, true, &x_, &P_)) return rejected();  // later steps unchanged
          done = true;
        } else {
          update(sp->pose, sp->R, false, &x_, &P_);
          ++j;
        }
      }
      if (t < end.stamp_ns) propagate(u, end, end.stamp_ns - t, &x_, &P_);
      entry(i).x = x_;
      entry(i).P = P_;
    }
    return accepted(z, Rz, k != last);
  }

  PoseResult rejected() {
    ++stats_.poses_outliers;
    estimate_.outlier_rejected = true;
    if (++consecutive_rejections_ >= config_.max_consecutive_rejections) {
      // The estimate, not the poses, is likely wrong: start again from the poses. Biases are kept
      // as priors.
      ++stats_.reinitializations;
      const Nominal x = latest().x;
      start_over();
      prior_b_w_ = x.b_w;
      prior_b_a_ = x.b_a;
      reset_pending_ = true;
    }
    return PoseResult::kOutlier;
  }

  PoseResult accepted(const PoseInput& z, const Matrix6d& Rz, bool delayed) {
    ++stats_.poses_fused;
    if (delayed) ++stats_.poses_delayed;
    consecutive_rejections_ = 0;
    estimate_.outlier_rejected = false;
    last_fused_stamp_ns_ = std::max(last_fused_stamp_ns_, z.stamp_ns);
    store_pose(z, Rz);
    return PoseResult::kFused;
  }

  // Sorted insert; drops poses that can no longer be re-applied (older than the buffer).
  void store_pose(const PoseInput& z, const Matrix6d& Rz) {
    const std::uint64_t oldest = ring_[slot(0)].imu.stamp_ns;
    int keep_from = 0;
    while (keep_from < poses_count_ &&
           poses_[static_cast<std::size_t>(keep_from)].pose.stamp_ns < oldest) {
      ++keep_from;
    }
    if (keep_from == 0 && poses_count_ == kPoseCapacity) keep_from = 1;
    if (keep_from > 0) {
      std::move(poses_.begin() + keep_from, poses_.begin() + poses_count_, poses_.begin());
      poses_count_ -= keep_from;
    }
    int pos = poses_count_;
    while (pos > 0 && poses_[static_cast<std::size_t>(pos - 1)].pose.stamp_ns > z.stamp_ns) {
      poses_[static_cast<std::size_t>(pos)] = poses_[static_cast<std::size_t>(pos - 1)];
      --pos;
    }
    poses_[static_cast<std::size_t>(pos)] = StoredPose{z, Rz};
    ++poses_count_;
  }

  void queue_pending(const PoseInput& z) {
    if (pending_count_ == kPendingCapacity) {
      ++stats_.poses_queue_overflow;
      std::move(pending_.begin() + 1, pending_.end(), pending_.begin());
      --pending_count_;
    }
    pending_[static_cast<std::size_t>(pending_count_++)] = z;
  }

  void fuse_due_pending() {
    int i = 0;
    while (i < pending_count_) {
      if (count_ > 0 && pending_[static_cast<std::size_t>(i)].stamp_ns <= latest().imu.stamp_ns) {
        const PoseInput z = pending_[static_cast<std::size_t>(i)];
        std::move(pending_.begin() + i + 1, pending_.begin() + pending_count_, pending_.begin() + i);
        --pending_count_;
        add_pose(z);
      } else {
        ++i;
      }
    }
  }

  void clear_history() {
    start_ = 0;
    count_ = 0;
    imu_gate_.reset();
    spike_filter_.reset();
  }

  // ---- initialization from the first poses (Sec. II-A); stationary gyro bias ----
  void start_over() {
    initialized_ = false;
    init_ = InitRecord{};
    poses_count_ = 0;
    pending_count_ = 0;
    consecutive_rejections_ = 0;
    init_stamp_ns_ = 0;
    last_fused_stamp_ns_ = 0;
    prior_b_w_.setZero();
    prior_b_a_.setZero();
  }

  PoseResult add_init_pose(const PoseInput& z) {
    if (init_.poses > 0 && z.stamp_ns <= init_.last.stamp_ns) {
      ++stats_.poses_too_old;  // out of order while initializing: nothing to fuse it into
      return PoseResult::kTooOld;
    }
    if (init_.poses == 0) {
      init_.first_stamp_ns = z.stamp_ns;
      init_.p_min = init_.p_max = z.p_W;
      // The window starts at the pose's stamp, not at its arrival: buffered samples count too.
      for (std::size_t i = 0; i < count_; ++i) {
        if (entry(i).imu.stamp_ns >= z.stamp_ns) add_to_sums(entry(i).imu, 1.0);
      }
    }
    init_.previous = init_.last;
    init_.last = z;
    ++init_.poses;
    init_.p_min = init_.p_min.cwiseMin(z.p_W);
    init_.p_max = init_.p_max.cwiseMax(z.p_W);
    try_initialize();
    return PoseResult::kInitializing;
  }

  void accumulate_init(const ImuInput& u) {
    if (init_.poses == 0 || u.stamp_ns < init_.first_stamp_ns) return;
    add_to_sums(u, 1.0);
  }
  void add_to_sums(const ImuInput& u, double sign) {
    init_.imu += sign;
    init_.sum_w += sign * u.w_B;
    init_.sum_w2 += sign * u.w_B.cwiseProduct(u.w_B);
    init_.sum_f += sign * u.f_B;
  }

  void try_initialize() {
    const InitConfig& ic = config_.init;
    if (init_.poses < ic.min_poses || count_ == 0) return;
    const double span = static_cast<double>(init_.last.stamp_ns - init_.first_stamp_ns) * kNsToS;
    if (span < ic.duration_s || latest().imu.stamp_ns < init_.last.stamp_ns ||
        ring_[slot(0)].imu.stamp_ns > init_.last.stamp_ns) {
      return;
    }
    const std::size_t k = index_at_or_before(init_.last.stamp_ns);
    const PoseInput& z = init_.last;
    // Window [first pose stamp, last pose stamp], whatever the poses' latency.
    for (std::size_t i = k + 1; i < count_; ++i) add_to_sums(entry(i).imu, -1.0);
    const CalibrationConfig& cc = config_.calibration;
    Nominal x;
    const double lambda = kCalibrated ? cc.initial_scale : 1.0;
    const Quaterniond q_BS = kCalibrated ? q_BS0_ : Quaterniond::Identity();
    const Vector3d p_BS = kCalibrated ? cc.initial_p_BS : Vector3d::Zero();
    x.q_WB = (z.q_WS * q_BS.conjugate()).normalized();
    x.p_W = z.p_W / lambda - x.q_WB.toRotationMatrix() * p_BS;
    if (ic.velocity_from_poses && init_.poses >= 2) {
      const double dt = static_cast<double>(z.stamp_ns - init_.previous.stamp_ns) * kNsToS;
      x.v_W = (z.p_W - init_.previous.p_W) / (lambda * dt);
    }
    // At rest the mean gyro is the bias (average over the init window), to within
    // sigma_g / sqrt(T) plus the walk over the window.
    const double n = init_.imu;
    bool stationary = false;
    if (n >= 10.0) {
      const Vector3d mean_w = init_.sum_w / n;
      const Vector3d var_w = (init_.sum_w2 / n - mean_w.cwiseProduct(mean_w)).cwiseMax(0.0);
      const double f_err = std::abs((init_.sum_f / n).norm() - config_.gravity_m_s2);
      stationary = var_w.maxCoeff() <= ic.stationary_gyro_std_rad_s * ic.stationary_gyro_std_rad_s &&
                   f_err <= ic.stationary_accel_tol_m_s2 &&
                   (init_.p_max - init_.p_min).maxCoeff() <= ic.stationary_position_tol_m;
      if (stationary) x.b_w = mean_w;
    }
    if (!stationary) x.b_w = prior_b_w_;
    x.b_a = prior_b_a_;
    x.scale = lambda;
    x.p_BS = p_BS;
    x.q_BS = q_BS;

    const Matrix6d Rz = z.has_covariance ? z.covariance : R_default_;
    MatrixN P = MatrixN::Zero();
    P.template block<3, 3>(kDp, kDp) = Rz.topLeftCorner<3, 3>() / (lambda * lambda);
    P.template block<3, 3>(kDv, kDv).diagonal().setConstant(ic.velocity_sigma_m_s * ic.velocity_sigma_m_s);
    const Matrix3d R_BS = q_BS.toRotationMatrix();
    P.template block<3, 3>(kDtheta, kDtheta) = R_BS * Rz.bottomRightCorner<3, 3>() * R_BS.transpose();
    const double T = std::max(span, 1e-3);
    const double var_bw = stationary ? q_gyro_ / T + q_gyro_bias_ * T
                                     : ic.gyro_bias_sigma_rad_s * ic.gyro_bias_sigma_rad_s;
    P.template block<3, 3>(kDbw, kDbw).diagonal().setConstant(var_bw);
    P.template block<3, 3>(kDba, kDba).diagonal().setConstant(ic.accel_bias_sigma_m_s2 * ic.accel_bias_sigma_m_s2);
    if constexpr (kCalibrated) {
      // p = z_p / lambda - R p_BS and R_WB = R_WS R_BS^T carry the calibration priors into p and
      // theta: dp = -p_S dlambda / lambda - R dp_BS, dtheta = -R_BS dtheta_S.
      const Matrix3d R = x.q_WB.toRotationMatrix();
      const Vector3d p_S = z.p_W / lambda;
      const double vs = cc.scale_sigma * cc.scale_sigma, vp = cc.p_BS_sigma_m * cc.p_BS_sigma_m;
      const double va = cc.attitude_BS_sigma_rad * cc.attitude_BS_sigma_rad;
      P(kDscale, kDscale) = vs;
      P.template block<3, 3>(kDpBS, kDpBS).diagonal().setConstant(vp);
      P.template block<3, 3>(kDthetaBS, kDthetaBS).diagonal().setConstant(va);
      P.template block<3, 3>(kDp, kDp) += (vs / (lambda * lambda)) * p_S * p_S.transpose() +
                                          vp * Matrix3d::Identity();
      P.template block<3, 1>(kDp, kDscale) = -(vs / lambda) * p_S;
      P.template block<3, 3>(kDp, kDpBS) = -vp * R;
      P.template block<3, 3>(kDtheta, kDtheta) += va * Matrix3d::Identity();
      P.template block<3, 3>(kDtheta, kDthetaBS) = -va * R_BS;
      P = P.template selfadjointView<Eigen::Upper>();
    }
    entry(k).x = x;
    entry(k).P = P;
    for (std::size_t i = k + 1; i < count_; ++i) {
      entry(i).x = entry(i - 1).x;
      entry(i).P = entry(i - 1).P;
      propagate(interval_start(i), entry(i).imu, entry(i).imu.stamp_ns - entry(i - 1).imu.stamp_ns,
                &entry(i).x, &entry(i).P);
    }
    initialized_ = true;
    init_stamp_ns_ = entry(k).imu.stamp_ns;
    last_fused_stamp_ns_ = z.stamp_ns;
    poses_count_ = 0;
    reset_pending_ = true;
  }

  // ---- output (at the IMU rate) ----
  void refresh_estimate(bool from_imu) {
    if (count_ == 0) return;
    const Entry& e = latest();
    estimate_.stamp_ns = e.imu.stamp_ns;
    if (from_imu) {
      estimate_.reset = reset_pending_;
      reset_pending_ = false;
    }
    if (!initialized_) {
      estimate_.mode = EstimatorMode::kInitializing;
      return;
    }
    const std::uint64_t timeout_ns =
        static_cast<std::uint64_t>(std::llround(config_.pose_timeout_s * 1e9));
    estimate_.mode = e.imu.stamp_ns > last_fused_stamp_ns_ + timeout_ns ? EstimatorMode::kDegraded
                                                                          : EstimatorMode::kOk;
    const Nominal& x = e.x;
    estimate_.p_W = x.p_W;
    estimate_.v_W = x.v_W;
    estimate_.q_WB = x.q_WB;
    estimate_.b_w_B = x.b_w;
    estimate_.b_a_B = x.b_a;
    estimate_.w_B = e.imu.w_B - x.b_w;
    estimate_.a_W = x.q_WB * (e.imu.f_B - x.b_a) - g_W_;
    estimate_.scale = x.scale;
    estimate_.p_BS = x.p_BS;
    estimate_.q_BS = x.q_BS;
    estimate_.variance = e.P.diagonal().template head<kCoreDim>();
  }

  struct InitRecord {
    int poses{0};
    std::uint64_t first_stamp_ns{0};
    PoseInput last, previous;
    Vector3d p_min{Vector3d::Zero()}, p_max{Vector3d::Zero()};
    double imu{0.0};
    Vector3d sum_w{Vector3d::Zero()}, sum_w2{Vector3d::Zero()}, sum_f{Vector3d::Zero()};
  };

  EkfConfig config_;
  Vector3d g_W_;
  double q_gyro_{0}, q_accel_{0}, q_gyro_bias_{0}, q_accel_bias_{0};  // PSDs (units^2 s)
  Matrix6d R_default_;
  Quaterniond q_BS0_;

  SampleGate imu_gate_;
  ImuSpikeFilter spike_filter_;
  SampleVerdict last_verdict_{SampleVerdict::kAccepted};
  std::vector<Entry> ring_;  // sized once in the constructor
  std::size_t start_{0}, count_{0};
  std::array<StoredPose, kPoseCapacity> poses_{};
  int poses_count_{0};
  std::array<PoseInput, kPendingCapacity> pending_{};
  int pending_count_{0};
  Nominal x_;  // replay scratch
  MatrixN P_;

  bool initialized_{false};
  bool reset_pending_{false};
  InitRecord init_;
  std::uint64_t init_stamp_ns_{0};
  std::uint64_t last_fused_stamp_ns_{0};
  int consecutive_rejections_{0};
  Vector3d prior_b_w_{Vector3d::Zero()}, prior_b_a_{Vector3d::Zero()};
};

void validate(const EkfConfig& c) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("PoseImuEkf: ") + what);
  };
  require(c.gravity_m_s2 > 0.0, "gravity must be > 0");
  require(c.imu.gyro_noise_density >= 0.0 && c.imu.gyro_random_walk >= 0.0 &&
              c.imu.accel_noise_density >= 0.0 && c.imu.accel_random_walk >= 0.0,
          "IMU noise densities must be finite and >= 0");
  require(c.pose.position_sigma_m > 0.0 && c.pose.attitude_sigma_rad > 0.0,
          "pose sigmas must be > 0");
  require(c.buffer_duration_s > 0.0 && c.imu_rate_hz > 0.0 &&
              c.buffer_duration_s * c.imu_rate_hz <= 10000.0,
          "buffer_duration * imu_rate_hz must be in (0, 10000]");
  require(c.max_imu_gap_s > 0.0 && c.future_tolerance_s >= 0.0 && c.pose_timeout_s > 0.0,
          "max_imu_gap and pose_timeout must be > 0, future_tolerance >= 0");
  require(c.gate_chi2 > 0.0 && c.max_consecutive_rejections >= 1, "bad gating parameters");
  require(c.init.min_poses >= 1 && c.init.duration_s >= 0.0 && c.init.velocity_sigma_m_s > 0.0 &&
              c.init.gyro_bias_sigma_rad_s > 0.0 && c.init.accel_bias_sigma_m_s2 > 0.0,
          "bad init parameters");
  require(!c.calibration.enabled ||
              (c.calibration.initial_scale > 0.0 && c.calibration.scale_sigma > 0.0 &&
               c.calibration.p_BS_sigma_m > 0.0 && c.calibration.attitude_BS_sigma_rad > 0.0),
          "bad calibration parameters");
}

std::unique_ptr<PoseImuEkf::Impl> make_impl(const EkfConfig& c) {
  validate(c);
  if (c.calibration.enabled) return std::make_unique<Filter<kCalibratedDim>>(c);
  return std::make_unique<Filter<kCoreDim>>(c);
}

}  // namespace

PoseImuEkf::PoseImuEkf(const EkfConfig& config) : impl_(make_impl(config)) {}
PoseImuEkf::~PoseImuEkf() = default;
PoseImuEkf::PoseImuEkf(PoseImuEkf&&) noexcept = default;
PoseImuEkf& PoseImuEkf::operator=(PoseImuEkf&&) noexcept = default;

const StateEstimate& PoseImuEkf::add_imu(const ImuInput& imu) { return impl_->add_imu(imu); }
// Sequence numbers first: a pose repeated or overtaken (one writer, numbered) would be fused twice or out of
// the order it was measured in. Stamps are the filter's to judge (delayed fusion, too old, far future).
PoseResult PoseImuEkf::add_pose(const PoseInput& pose) {
  Impl& e = *impl_;
  if (pose.seq != 0 && e.last_pose_seq_ != 0 && pose.seq != 1 && pose.seq <= e.last_pose_seq_) {
    if (pose.seq == e.last_pose_seq_) {
      ++e.stats_.poses_duplicate;
      return PoseResult::kDuplicate;
    }
    ++e.stats_.poses_reordered;
    return PoseResult::kReordered;
  }
  if (pose.seq != 0) e.last_pose_seq_ = pose.seq;
  return e.add_pose(pose);
}
void PoseImuEkf::reset() {
  impl_->last_pose_seq_ = 0;
  impl_->reset();
}
const StateEstimate& PoseImuEkf::estimate() const { return impl_->estimate_; }
const EkfStatistics& PoseImuEkf::statistics() const { return impl_->stats_; }
int PoseImuEkf::error_dim() const { return impl_->error_dim(); }
SampleVerdict PoseImuEkf::last_imu_verdict() const { return impl_->last_imu_verdict(); }
Eigen::Matrix<double, kCoreDim, kCoreDim> PoseImuEkf::core_covariance() const {
  return impl_->core_covariance();
}
Eigen::Matrix<double, 7, 1> PoseImuEkf::calibration_variance() const {
  return impl_->calibration_variance();
}

}  // namespace mavstack::estimation
