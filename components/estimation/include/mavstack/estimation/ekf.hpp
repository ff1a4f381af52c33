#pragma once
// Error-state EKF fusing a 1 kHz IMU with delayed 20 Hz poses (Sec. II-A, Eq. 1). Pure core:
// Eigen + std only; time arrives as message stamps (ns), never from a clock.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>

#include "mavstack/common/sample_gate.hpp"
#include "mavstack/estimation/ekf_config.hpp"

namespace mavstack::estimation {

/// Error-state layout. Core (always): [dp_W, dv_W, dtheta_B, db_w, db_a] (15). With calibration
/// enabled: [dlambda, dp_BS, dtheta_S] appended (22).
/// Attitude error convention: LOCAL (right) perturbation, R_WB = R_hat_WB * Exp(dtheta_B), so
/// dtheta is a small rotation in the body frame; likewise R_BS = R_hat_BS * Exp(dtheta_S).
enum ErrorIndex : int {
  kDp = 0, kDv = 3, kDtheta = 6, kDbw = 9, kDba = 12, kCoreDim = 15,
  kDscale = 15, kDpBS = 16, kDthetaBS = 19, kCalibratedDim = 22,
};

/// One IMU reading at its stamp (the sim's and the IDL's ImuSample).
struct ImuInput {
  std::uint64_t stamp_ns{0};
  Eigen::Vector3d w_B{Eigen::Vector3d::Zero()};  // gyro (rad/s), B
  Eigen::Vector3d f_B{Eigen::Vector3d::Zero()};  // specific force (m/s^2), B; +g on z_B at rest
  std::uint64_t seq{0};  // the writer's header.seq (0: unnumbered, stamps are checked alone)
};

/// A pose of the sensor frame S (S = B unless calibration says otherwise), valid at stamp_ns.
struct PoseInput {
  std::uint64_t stamp_ns{0};                                    // valid time, not arrival time
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};                 // (m), W
  Eigen::Quaterniond q_WS{Eigen::Quaterniond::Identity()};      // sensor attitude
  bool has_covariance{false};  // false: the configured pose noise is used
  // [p_W (m^2); small rotation in S (rad^2)], symmetric positive definite.
  Eigen::Matrix<double, 6, 6> covariance{Eigen::Matrix<double, 6, 6>::Identity()};
  std::uint64_t seq{0};  // the writer's header.seq (0: unnumbered, not checked)
};

enum class EstimatorMode : std::uint8_t {
  kInitializing,  // no estimate yet: the outputs are not to be used
  kOk,
  kDegraded,  // no accepted pose for longer than pose_timeout_s: dead reckoning on the IMU
};

/// The estimate at the latest IMU stamp (Eq. 1 plus what the controller needs, Sec. III-B).
struct StateEstimate {
  std::uint64_t stamp_ns{0};
  EstimatorMode mode{EstimatorMode::kInitializing};
  bool outlier_rejected{false};  // the latest pose was gated out
  bool reset{false};             // first output after reset() or a re-initialization
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_W{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d w_B{Eigen::Vector3d::Zero()};  // bias-corrected gyro (rad/s)
  Eigen::Vector3d a_W{Eigen::Vector3d::Zero()};  // R (f_B - b_a) - g z_W: measured accel. (m/s^2)
  Eigen::Vector3d b_w_B{Eigen::Vector3d::Zero()};  // gyro bias (rad/s)
  Eigen::Vector3d b_a_B{Eigen::Vector3d::Zero()};  // accel bias (m/s^2)
  double scale{1.0};                               // lambda (calibration only)
  Eigen::Vector3d p_BS{Eigen::Vector3d::Zero()};   // sensor origin in B (m)
  Eigen::Quaterniond q_BS{Eigen::Quaterniond::Identity()};
  Eigen::Matrix<double, kCoreDim, 1> variance{Eigen::Matrix<double, kCoreDim, 1>::Zero()};  // diag P
};

/// What happened to one pose.
enum class PoseResult : std::uint8_t {
  kFused,        // at its stamp, re-propagated to the latest IMU stamp if it was in the past
  kQueued,       // slightly ahead of the IMU (<= future_tolerance_s): fused when the IMU passes it
  kInitializing, // consumed by the initialization
  kOutlier,      // Mahalanobis gate
  kTooOld,       // older than the buffer (or than the initialization)
  kFuture,       // further ahead of the IMU than future_tolerance_s
  kInvalid,      // non-finite values or covariance
  kDuplicate,    // the sequence number of the previous pose again
  kReordered,    // an older sequence number than the previous pose's (not 1: a restarted writer)
};

/// Counters since construction (reset() keeps them).
struct EkfStatistics {
  std::uint64_t imu_samples{0};
  std::uint64_t imu_rejected{0};  // all of imu_gate.rejected(): duplicate, reordered, far future, non-finite
  SampleGateCounters imu_gate;    // the IMU stream's checks (mavstack/common/sample_gate.hpp)
  std::uint64_t imu_gaps{0};      // steps longer than max_imu_gap_s (propagated anyway)
  std::uint64_t imu_spikes{0};    // samples replaced by the previous one (mavstack/common/imu_spike_filter.hpp)
  std::uint64_t poses_fused{0};
  std::uint64_t poses_delayed{0};  // fused in the past with re-propagation
  std::uint64_t poses_outliers{0};
  std::uint64_t poses_too_old{0};
  std::uint64_t poses_future{0};
  std::uint64_t poses_invalid{0};
  std::uint64_t poses_duplicate{0};  // numbered poses: fused once, not twice
  std::uint64_t poses_reordered{0};
  std::uint64_t poses_queue_overflow{0};  // queued poses displaced by newer ones
  std::uint64_t reinitializations{0};     // after max_consecutive_rejections
  std::uint64_t timeline_restarts{0};     // started over on a new IMU timeline (imu_gate.timeline_changes)
  std::uint64_t resets{0};                // reset() calls
  double last_nis{0.0};                   // r^T S^-1 r of the latest gated pose (6 dof)
};

/// Error-state EKF (Sec. II-A): nominal state p_W, v_W, q_WB, b_w, b_a (Eq. 1); propagation on
/// every IMU sample, update on every pose at its own stamp. No heap allocation after
/// construction; no exceptions after construction (bad input is counted and ignored).
class PoseImuEkf {
 public:
  /// @throws std::invalid_argument if the config is inconsistent (the loader checks the same).
  explicit PoseImuEkf(const EkfConfig& config);
  ~PoseImuEkf();
  PoseImuEkf(PoseImuEkf&&) noexcept;
  PoseImuEkf& operator=(PoseImuEkf&&) noexcept;

  /// Propagates to imu.stamp_ns (dt from consecutive stamps). Every sample passes a SampleGate first: a
  /// duplicate, reordered, far-future (more than 1 s ahead) or non-finite sample is ignored and counted,
  /// and the returned estimate is then the previous one. A new timeline (the gate's kNewTimeline: the
  /// plant restarted) starts the filter over as reset() does.
  const StateEstimate& add_imu(const ImuInput& imu);
  /// What the gate said about the latest add_imu() sample (accepted() true: it was used).
  SampleVerdict last_imu_verdict() const;
  /// Fuses a pose at its stamp (see PoseResult).
  PoseResult add_pose(const PoseInput& pose);
  /// Back to initializing from the next samples and poses: the IMU history and its timeline are cleared,
  /// so a reset recovers from any stamp seen before. Statistics are kept, resets counted.
  void reset();

  const StateEstimate& estimate() const;
  const EkfStatistics& statistics() const;
  /// Active error-state dimension: 15, or 22 with calibration.
  int error_dim() const;
  /// Error covariance at the latest IMU stamp, top-left 15x15 block (ordering of ErrorIndex).
  Eigen::Matrix<double, kCoreDim, kCoreDim> core_covariance() const;
  /// Variances of [lambda, p_BS, dtheta_S] (zero without calibration).
  Eigen::Matrix<double, 7, 1> calibration_variance() const;

  class Impl;  // templated on the error dimension in the .cpp

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace mavstack::estimation
