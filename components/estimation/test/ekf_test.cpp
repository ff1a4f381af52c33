// Behaviour of the EKF on simulated flights (plant core, no DDS) and on synthetic inputs:
// delayed and out-of-order poses, outliers, yaw wrap-around, dropouts, stamps, reset, biases,
// calibration.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "ekf_sim_harness.hpp"

namespace mavstack::estimation::test {
namespace {

constexpr double kG = 9.81;
constexpr double kPositionSigma = 0.01;  // m: the pose noise of Sec. V

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.conjugate() * b).angle();
}

// --- synthetic input: at rest at the origin, level ---
ImuInput rest_imu(std::uint64_t stamp_ns) {
  return {stamp_ns, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, kG)};
}
PoseInput origin_pose(std::uint64_t stamp_ns, const Eigen::Vector3d& p_W = Eigen::Vector3d::Zero()) {
  PoseInput p;
  p.stamp_ns = stamp_ns;
  p.p_W = p_W;
  return p;
}
// Feeds [from, to) ms of rest IMU with an on-time pose every 50 ms.
void feed_rest(PoseImuEkf* ekf, int from_ms, int to_ms) {
  for (int ms = from_ms; ms < to_ms; ++ms) {
    ekf->add_imu(rest_imu(static_cast<std::uint64_t>(ms) * kMs));
    if (ms % 50 == 0) ekf->add_pose(origin_pose(static_cast<std::uint64_t>(ms) * kMs));
  }
}

// At rest, the stationary initialization finds the gyro bias to within 4 sigma of the mean of
// N = 500 samples, sigma = gyro_noise_density / sqrt(T_init).
TEST(Ekf, StationaryInitializationEstimatesGyroBias) {
  RunOptions o;
  o.duration_s = 0.6;
  o.sim.imu.gyro_initial_bias = Eigen::Vector3d(0.01, -0.02, 0.005);
  const Flight run = fly(o);
  const StateEstimate& e = run.samples.back().estimate;
  ASSERT_EQ(e.mode, EstimatorMode::kOk);
  const double sigma = o.ekf.imu.gyro_noise_density / std::sqrt(o.ekf.init.duration_s);
  EXPECT_LT((e.b_w_B - run.samples.back().truth.gyro_bias_B).cwiseAbs().maxCoeff(), 4.0 * sigma);
  EXPECT_LT(e.w_B.norm(), 0.01);  // bias-corrected rates at rest: noise only
  EXPECT_LT(e.a_W.norm(), 0.5);   // gravity removed; accel bias still unknown (prior 0.1/axis)
}

// Without the stationary estimate (gyro threshold 0) both biases converge in the circle flight:
// after 8 s (5 s of manoeuvre) gyro bias within 1e-3 rad/s and accel bias within 0.03 m/s^2 per
// axis, i.e. 10x and 3x below their priors, and within 4 sigma of the filter's own variance.
TEST(Ekf, BiasesConvergeWithinEightSeconds) {
  RunOptions o;
  o.manoeuvre = Manoeuvre::kCircle;
  o.duration_s = 8.0;
  o.sim.imu.gyro_initial_bias = Eigen::Vector3d(0.01, -0.008, 0.006);
  o.sim.imu.accel_initial_bias = Eigen::Vector3d(0.15, -0.1, 0.08);
  o.ekf.init.stationary_gyro_std_rad_s = 1e-12;
  const Flight run = fly(o);
  const Sample& end = run.samples.back();
  const Vector15d err = error_state(end.truth, end.estimate);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(err[kDbw + i]), 1e-3) << "axis " << i;
    EXPECT_LT(std::abs(err[kDba + i]), 0.03) << "axis " << i;
    EXPECT_LT(std::abs(err[kDbw + i]), 4.0 * std::sqrt(end.estimate.variance[kDbw + i]));
    EXPECT_LT(std::abs(err[kDba + i]), 4.0 * std::sqrt(end.estimate.variance[kDba + i]));
  }
  std::printf("[ stats    ] bias errors after 8 s: gyro %.2e %.2e %.2e rad/s, accel %.4f %.4f %.4f m/s^2\n",
              err[kDbw], err[kDbw + 1], err[kDbw + 2], err[kDba], err[kDba + 1], err[kDba + 2]);
}

// A 50 ms pose latency, fused at the stamps with re-propagation, gives the on-time estimate:
// right after a delayed pose is fused the state equals the on-time run's at the same IMU stamp
// (same poses, same IMU, same arithmetic), to 1e-9.
TEST(Ekf, DelayedPosesMatchOnTimePoses) {
  RunOptions o;
  o.manoeuvre = Manoeuvre::kCircle;
  o.duration_s = 8.0;
  const Flight on_time = fly(o);
  o.sim.pose.latency_s = 0.05;
  const Flight delayed = fly(o);
  EXPECT_EQ(delayed.stats.poses_delayed, delayed.stats.poses_fused);
  EXPECT_GT(delayed.stats.poses_fused, 140u);
  std::map<std::uint64_t, StateEstimate> reference;
  for (const Sample& s : on_time.samples) reference[s.estimate.stamp_ns] = s.estimate;
  double max_dp = 0.0, max_dq = 0.0;
  for (const StateEstimate& d : delayed.after_pose) {
    const StateEstimate& r = reference.at(d.stamp_ns);
    max_dp = std::max(max_dp, (d.p_W - r.p_W).norm() + (d.v_W - r.v_W).norm());
    max_dq = std::max(max_dq, angle_between(d.q_WB, r.q_WB));
  }
  EXPECT_LT(max_dp, 1e-9);
  EXPECT_LT(max_dq, 1e-9);
  // Between poses the delayed run predicts 50 ms further: its error vs truth stays small.
  double sum_on = 0.0, sum_delayed = 0.0;
  for (std::size_t i = 3000; i < on_time.samples.size(); ++i) {
    sum_on += (on_time.samples[i].estimate.p_W - on_time.samples[i].truth.p_W).squaredNorm();
    sum_delayed += (delayed.samples[i].estimate.p_W - delayed.samples[i].truth.p_W).squaredNorm();
  }
  const double n = static_cast<double>(on_time.samples.size() - 3000);
  std::printf("[ stats    ] position RMS vs truth: on time %.2f mm, 50 ms late %.2f mm\n",
              1e3 * std::sqrt(sum_on / n), 1e3 * std::sqrt(sum_delayed / n));
  EXPECT_LT(std::sqrt(sum_delayed / n), 1.5 * std::sqrt(sum_on / n));
}

// Poses swapped in pairs (each second pose held back one period, 30 ms latency on top) give
// the in-order estimate: the accepted later pose is re-applied after the earlier one.
TEST(Ekf, OutOfOrderPosesGiveInOrderEstimate) {
  RunOptions o;
  o.manoeuvre = Manoeuvre::kCircle;
  o.duration_s = 6.0;
  o.sim.pose.latency_s = 0.03;
  const Flight in_order = fly(o);
  std::vector<PoseInput> held;
  std::vector<std::uint64_t> swapped_steps;
  o.pose_hook = [&](std::vector<PoseInput>* poses) {
    // After the initialization (which takes poses in order only).
    if (poses->empty() || poses->front().stamp_ns < 1500 * kMs) return;
    if (held.empty()) {
      held = *poses;
      poses->clear();
    } else {
      poses->insert(poses->end(), held.begin(), held.end());  // the newer one first
      held.clear();
    }
  };
  const Flight swapped = fly(o);
  std::map<std::uint64_t, StateEstimate> reference;
  for (const StateEstimate& e : in_order.after_pose) reference[e.stamp_ns] = e;
  int compared = 0;
  double max_dp = 0.0;
  for (const StateEstimate& e : swapped.after_pose) {  // after each pair: same poses as in order
    const auto it = reference.find(e.stamp_ns);
    ASSERT_NE(it, reference.end());
    max_dp = std::max(max_dp, (e.p_W - it->second.p_W).norm());
    ++compared;
  }
  EXPECT_GT(compared, 50);
  EXPECT_LT(max_dp, 1e-9);
  EXPECT_GT(swapped.stats.poses_delayed, 50u);
}

// A 1 m jump in one pose is gated out and counted; the estimate is exactly that of the run
// without that pose.
TEST(Ekf, OutlierPoseIsRejectedAndCounted) {
  constexpr std::uint64_t kOutlierStamp = 5000 * kMs;
  RunOptions o;
  o.duration_s = 7.0;
  o.pose_hook = [](std::vector<PoseInput>* poses) {
    poses->erase(std::remove_if(poses->begin(), poses->end(),
                                [](const PoseInput& p) { return p.stamp_ns == kOutlierStamp; }),
                 poses->end());
  };
  const Flight without = fly(o);
  bool flagged = false;
  o.pose_hook = [](std::vector<PoseInput>* poses) {
    for (PoseInput& p : *poses) {
      if (p.stamp_ns == kOutlierStamp) p.p_W.x() += 1.0;
    }
  };
  o.step_hook = [&](const PoseImuEkf& ekf, const sim::GroundTruth& g) {
    if (g.stamp_ns == kOutlierStamp) flagged = ekf.estimate().outlier_rejected;
  };
  const Flight with = fly(o);
  EXPECT_EQ(with.stats.poses_outliers, without.stats.poses_outliers + 1);
  EXPECT_TRUE(flagged);
  EXPECT_EQ(with.samples.back().estimate.p_W, without.samples.back().estimate.p_W);
  EXPECT_EQ(with.samples.back().estimate.q_WB.coeffs(), without.samples.back().estimate.q_WB.coeffs());
}

// Yaw crosses +-pi during the circle: the attitude error stays within 1 deg and the estimate
// moves by no more than the measured rotation per step (no 2 pi jump); the covariance stays
// symmetric positive definite throughout.
TEST(Ekf, YawWrapAroundHasNoJump) {
  RunOptions o;
  o.manoeuvre = Manoeuvre::kCircle;
  o.duration_s = 9.0;
  double min_eigenvalue = 1.0, max_asymmetry = 0.0;
  o.step_hook = [&](const PoseImuEkf& ekf, const sim::GroundTruth&) {
    if (ekf.estimate().mode == EstimatorMode::kInitializing) return;
    const auto P = ekf.core_covariance();
    max_asymmetry = std::max(max_asymmetry, (P - P.transpose()).cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kCoreDim, kCoreDim>> eig(
        P, Eigen::EigenvaluesOnly);
    min_eigenvalue = std::min(min_eigenvalue, eig.eigenvalues().minCoeff());
  };
  const Flight run = fly(o);
  int wraps = 0;
  double max_error = 0.0, max_excess = 0.0;
  for (std::size_t i = 1000; i < run.samples.size(); ++i) {
    const Sample& a = run.samples[i - 1];
    const Sample& b = run.samples[i];
    const auto yaw = [](const Eigen::Quaterniond& q) {
      const Eigen::Matrix3d R = q.toRotationMatrix();
      return std::atan2(R(1, 0), R(0, 0));
    };
    if (std::abs(yaw(b.truth.q_WB) - yaw(a.truth.q_WB)) > kPi) ++wraps;
    max_error = std::max(max_error, angle_between(b.estimate.q_WB, b.truth.q_WB));
    // Per 1 ms step: the rotation the gyro measured, plus what one update may correct.
    max_excess = std::max(max_excess, angle_between(a.estimate.q_WB, b.estimate.q_WB) -
                                          b.estimate.w_B.norm() * 1e-3);
  }
  EXPECT_GE(wraps, 1);
  EXPECT_LT(max_error, 1.0 * kPi / 180.0);
  EXPECT_LT(max_excess, 0.2 * kPi / 180.0);
  EXPECT_LT(max_asymmetry, 1e-15);
  EXPECT_GT(min_eigenvalue, 0.0);
}

// A 1 s pose dropout: degraded once no pose came for pose_timeout_s, the position variance
// grows monotonically while dead reckoning (more than doubling over the 0.8 s), and the first pose after the dropout brings back ok (no
// re-initialization: the grown covariance lets the gate accept it), with the error back under
// 3 sigma of the pose noise within 0.5 s.
TEST(Ekf, DegradedDuringPoseDropoutAndRecovers) {
  RunOptions o;
  o.duration_s = 8.0;
  o.sim.faults.pose_dropouts.push_back({5.0, 1.0});
  const Flight run = fly(o);
  const std::uint64_t degraded_from = 4950 * kMs + static_cast<std::uint64_t>(o.ekf.pose_timeout_s * 1e9);
  double first_variance = 0.0, last_variance = 0.0;
  bool grew = true;
  for (const Sample& s : run.samples) {
    const std::uint64_t t = s.truth.stamp_ns;
    if (t > 2000 * kMs && t <= degraded_from) {
      EXPECT_EQ(s.estimate.mode, EstimatorMode::kOk) << t;
    }
    if (t > degraded_from && t < 6000 * kMs) {
      EXPECT_EQ(s.estimate.mode, EstimatorMode::kDegraded) << t;
      if (first_variance == 0.0) first_variance = s.estimate.variance[kDp];
      grew = grew && s.estimate.variance[kDp] > last_variance;
      last_variance = s.estimate.variance[kDp];
    }
    if (t > 6001 * kMs) {
      EXPECT_EQ(s.estimate.mode, EstimatorMode::kOk) << t;
    }
    if (t > 6500 * kMs) {
      EXPECT_LT((s.estimate.p_W - s.truth.p_W).norm(), 3.0 * std::sqrt(3.0) * kPositionSigma) << t;
    }
  }
  EXPECT_TRUE(grew);
  EXPECT_GT(last_variance, 2.0 * first_variance);
  EXPECT_EQ(run.stats.reinitializations, 0u);
}

// Poses older than the buffer, too far in the future, or not finite are refused and counted;
// one slightly ahead of the IMU waits and is fused once the IMU reaches its stamp.
TEST(Ekf, TooOldFutureAndInvalidPosesAreCounted) {
  PoseImuEkf ekf{EkfConfig{}};
  feed_rest(&ekf, 0, 1000);  // last IMU at 999 ms
  ASSERT_EQ(ekf.estimate().mode, EstimatorMode::kOk);
  const EkfStatistics before = ekf.statistics();
  EXPECT_EQ(ekf.add_pose(origin_pose(999 * kMs - 300 * kMs)), PoseResult::kTooOld);
  EXPECT_EQ(ekf.add_pose(origin_pose(999 * kMs + 50 * kMs)), PoseResult::kFuture);
  PoseInput bad = origin_pose(990 * kMs);
  bad.p_W.x() = std::nan("");
  EXPECT_EQ(ekf.add_pose(bad), PoseResult::kInvalid);
  EXPECT_EQ(ekf.add_pose(origin_pose(999 * kMs + 5 * kMs)), PoseResult::kQueued);
  EXPECT_EQ(ekf.add_pose(origin_pose(999 * kMs - 100 * kMs)), PoseResult::kFused);  // delayed
  const EkfStatistics& s = ekf.statistics();
  EXPECT_EQ(s.poses_too_old, before.poses_too_old + 1);
  EXPECT_EQ(s.poses_future, before.poses_future + 1);
  EXPECT_EQ(s.poses_invalid, before.poses_invalid + 1);
  EXPECT_EQ(s.poses_delayed, before.poses_delayed + 1);
  for (int ms = 1000; ms <= 1004; ++ms) ekf.add_imu(rest_imu(static_cast<std::uint64_t>(ms) * kMs));
  EXPECT_EQ(s.poses_fused, before.poses_fused + 2);  // the queued one, at 1004 ms
}

// Numbered poses (header.seq): one repeated is not fused a second time, an older one is not fused out of
// order; both are counted. A writer that starts again at 1 is followed, unnumbered poses are not checked,
// and after a reset any number is the first.
TEST(Ekf, DuplicateAndReorderedPosesAreRejectedAndCounted) {
  PoseImuEkf ekf{EkfConfig{}};
  feed_rest(&ekf, 0, 1000);  // last IMU at 999 ms
  ASSERT_EQ(ekf.estimate().mode, EstimatorMode::kOk);
  const EkfStatistics before = ekf.statistics();
  auto numbered = [](std::uint64_t stamp_ns, std::uint64_t seq) {
    PoseInput p = origin_pose(stamp_ns);
    p.seq = seq;
    return p;
  };
  EXPECT_EQ(ekf.add_pose(numbered(950 * kMs, 100)), PoseResult::kFused);
  const Eigen::Matrix<double, kCoreDim, kCoreDim> P = ekf.core_covariance();
  EXPECT_EQ(ekf.add_pose(numbered(950 * kMs, 100)), PoseResult::kDuplicate);
  EXPECT_EQ(ekf.add_pose(numbered(900 * kMs, 99)), PoseResult::kReordered);
  EXPECT_EQ(ekf.core_covariance(), P) << "a rejected pose changed the filter";
  EXPECT_EQ(ekf.add_pose(numbered(960 * kMs, 101)), PoseResult::kFused);
  EXPECT_EQ(ekf.add_pose(numbered(970 * kMs, 1)), PoseResult::kFused);  // the writer restarted
  EXPECT_EQ(ekf.add_pose(origin_pose(980 * kMs)), PoseResult::kFused);  // unnumbered
  const EkfStatistics& s = ekf.statistics();
  EXPECT_EQ(s.poses_duplicate, before.poses_duplicate + 1);
  EXPECT_EQ(s.poses_reordered, before.poses_reordered + 1);
  EXPECT_EQ(s.poses_fused, before.poses_fused + 4);
  ekf.reset();
  feed_rest(&ekf, 1000, 1200);
  EXPECT_NE(ekf.add_pose(numbered(1150 * kMs, 50)), PoseResult::kReordered);
  EXPECT_EQ(s.poses_reordered, before.poses_reordered + 1);
}

// Duplicate, backwards and non-finite IMU samples are ignored and counted, the estimate kept;
// a long step is counted as a gap and propagated.
TEST(Ekf, BadImuStampsAreIgnoredAndCounted) {
  PoseImuEkf ekf{EkfConfig{}};
  feed_rest(&ekf, 0, 1000);
  const StateEstimate before = ekf.estimate();
  ekf.add_imu(rest_imu(999 * kMs));  // duplicate
  ekf.add_imu(rest_imu(500 * kMs));  // backwards
  ImuInput nan_sample = rest_imu(1000 * kMs);
  nan_sample.w_B.x() = std::nan("");
  ekf.add_imu(nan_sample);
  EXPECT_EQ(ekf.statistics().imu_rejected, 3u);
  EXPECT_EQ(ekf.estimate().stamp_ns, before.stamp_ns);
  EXPECT_EQ(ekf.estimate().p_W, before.p_W);
  ekf.add_imu(rest_imu(1100 * kMs));  // 101 ms step
  EXPECT_EQ(ekf.statistics().imu_gaps, 1u);
  EXPECT_EQ(ekf.estimate().stamp_ns, 1100 * kMs);
  EXPECT_GT(ekf.estimate().variance[kDv], before.variance[kDv]);
  EXPECT_TRUE(ekf.estimate().p_W.allFinite());
}

// reset() returns to initializing, flags the next output, and the filter starts again from
// the poses that follow.
TEST(Ekf, ResetReinitializesFromPoses) {
  PoseImuEkf ekf{EkfConfig{}};
  feed_rest(&ekf, 0, 1000);
  ASSERT_EQ(ekf.estimate().mode, EstimatorMode::kOk);
  ekf.reset();
  EXPECT_EQ(ekf.estimate().mode, EstimatorMode::kInitializing);
  EXPECT_TRUE(ekf.add_imu(rest_imu(1000 * kMs)).reset);
  EXPECT_FALSE(ekf.add_imu(rest_imu(1001 * kMs)).reset);
  for (int ms = 1002; ms < 2000; ++ms) {
    ekf.add_imu(rest_imu(static_cast<std::uint64_t>(ms) * kMs));
    if (ms % 50 == 0) ekf.add_pose(origin_pose(static_cast<std::uint64_t>(ms) * kMs, Eigen::Vector3d(1, 2, 3)));
  }
  EXPECT_EQ(ekf.estimate().mode, EstimatorMode::kOk);
  EXPECT_LT((ekf.estimate().p_W - Eigen::Vector3d(1, 2, 3)).norm(), 0.02);
  EXPECT_EQ(ekf.statistics().resets, 1u);
}

// Issue 21: one IMU sample stamped an hour ahead used to be taken, and every later sample was then
// "backwards": the filter went blind for good. Now it is rejected and counted, and the filter keeps
// estimating: every later estimate is at its sample's stamp and within 5 pose sigmas of the truth.
TEST(Ekf, FarFutureImuSampleIsRejectedAndTheFilterKeepsEstimating) {
  constexpr std::uint64_t kInjectAt = 2000 * kMs;
  constexpr std::uint64_t kHour = 3'600'000 * kMs;
  RunOptions o;
  o.duration_s = 4.0;
  o.imu_hook = [&](PoseImuEkf* ekf, const ImuInput& next) {
    if (next.stamp_ns != kInjectAt) return;
    ImuInput future = next;
    future.stamp_ns += kHour;
    ekf->add_imu(future);
    EXPECT_EQ(ekf->last_imu_verdict(), SampleVerdict::kFuture);
  };
  const Flight run = fly(o);
  EXPECT_EQ(run.stats.imu_gate.future, 1u);
  EXPECT_EQ(run.stats.imu_rejected, 1u);
  double worst = 0.0;
  for (const Sample& s : run.samples) {
    if (s.truth.stamp_ns < kInjectAt) continue;
    ASSERT_EQ(s.estimate.stamp_ns, s.truth.stamp_ns) << "the filter stopped at " << s.estimate.stamp_ns;
    ASSERT_EQ(s.estimate.mode, EstimatorMode::kOk) << "at " << s.truth.stamp_ns;
    worst = std::max(worst, (s.estimate.p_W - s.truth.p_W).norm());
  }
  EXPECT_LT(worst, 5.0 * kPositionSigma);
}

// A reset always recovers: after a run of samples on a timeline an hour ahead (accepted: it is the only
// one there is), reset() and samples from 0 initialize the filter again; before, the kept history made
// every one of them "backwards".
TEST(Ekf, ResetRecoversFromAnyEarlierTimeline) {
  constexpr std::uint64_t kHour = 3'600'000 * kMs;
  PoseImuEkf ekf{EkfConfig{}};
  for (int ms = 0; ms < 100; ++ms) ekf.add_imu(rest_imu(kHour + static_cast<std::uint64_t>(ms) * kMs));
  ekf.reset();
  feed_rest(&ekf, 0, 1000);
  EXPECT_EQ(ekf.statistics().imu_rejected, 0u);
  EXPECT_EQ(ekf.estimate().stamp_ns, 999 * kMs);
  EXPECT_EQ(ekf.estimate().mode, EstimatorMode::kOk);
  EXPECT_LT(ekf.estimate().p_W.norm(), 0.02);
}

// The plant restarted (stamps from 0 again): after the gate's timeline_samples agreeing samples the
// filter starts over on the new timeline, flags the output as reset and initializes from the poses.
TEST(Ekf, NewImuTimelineStartsTheFilterOver) {
  PoseImuEkf ekf{EkfConfig{}};
  feed_rest(&ekf, 5000, 6000);
  ASSERT_EQ(ekf.estimate().mode, EstimatorMode::kOk);
  const int votes = SampleGateConfig{}.timeline_samples;
  for (int ms = 0; ms < votes - 1; ++ms) ekf.add_imu(rest_imu(static_cast<std::uint64_t>(ms) * kMs));
  EXPECT_EQ(ekf.estimate().stamp_ns, 5999 * kMs) << "adopted before the votes were in";
  const StateEstimate& first = ekf.add_imu(rest_imu(static_cast<std::uint64_t>(votes - 1) * kMs));
  EXPECT_EQ(ekf.last_imu_verdict(), SampleVerdict::kNewTimeline);
  EXPECT_TRUE(first.reset);
  EXPECT_EQ(first.mode, EstimatorMode::kInitializing);
  feed_rest(&ekf, votes, 1000);
  EXPECT_EQ(ekf.estimate().mode, EstimatorMode::kOk);
  EXPECT_EQ(ekf.statistics().timeline_restarts, 1u);
  EXPECT_EQ(ekf.statistics().imu_gate.reordered, static_cast<std::uint64_t>(votes - 1));
}

// A pose source that jumps for good (a re-referenced motion-capture frame) is first gated,
// then after max_consecutive_rejections the filter re-initializes on it.
TEST(Ekf, PersistentJumpLeadsToReinitialization) {
  const EkfConfig config;
  PoseImuEkf ekf{config};
  feed_rest(&ekf, 0, 1000);
  const Eigen::Vector3d jumped(2.0, 0.0, 0.0);
  for (int ms = 1000; ms < 3000; ++ms) {
    ekf.add_imu(rest_imu(static_cast<std::uint64_t>(ms) * kMs));
    if (ms % 50 == 0) ekf.add_pose(origin_pose(static_cast<std::uint64_t>(ms) * kMs, jumped));
  }
  EXPECT_EQ(ekf.statistics().poses_outliers, static_cast<std::uint64_t>(config.max_consecutive_rejections));
  EXPECT_EQ(ekf.statistics().reinitializations, 1u);
  EXPECT_EQ(ekf.estimate().mode, EstimatorMode::kOk);
  EXPECT_LT((ekf.estimate().p_W - jumped).norm(), 0.02);
}

// Calibration on (22 states): poses of a sensor scaled by 1.1, offset 5 cm and rotated 5 deg
// from B. After the 10 s circle the priors (0.1, 10 cm, 5.7 deg) have shrunk to below 0.5%,
// 1 cm and 0.2 deg, every calibration error is within 3.5 of its sigma, the scale within 1%
// and the body position within 2 cm.
TEST(Ekf, CalibrationEstimatesScaleAndSensorTransform) {
  const double kScale = 1.1;
  const Eigen::Vector3d kPBS(0.05, -0.03, 0.04);
  const Eigen::Quaterniond kQBS(
      Eigen::AngleAxisd(5.0 * kPi / 180.0, Eigen::Vector3d(1, 2, 3).normalized()));
  RunOptions o;
  o.manoeuvre = Manoeuvre::kCircle;
  o.duration_s = 10.0;
  o.ekf.calibration.enabled = true;
  o.pose_hook = [&](std::vector<PoseInput>* poses) {
    for (PoseInput& p : *poses) {
      p.p_W = kScale * (p.p_W + p.q_WS * kPBS);
      p.q_WS = p.q_WS * kQBS;
    }
  };
  Eigen::Matrix<double, 7, 1> variance;
  int dim = 0;
  o.step_hook = [&](const PoseImuEkf& ekf, const sim::GroundTruth&) {
    variance = ekf.calibration_variance();
    dim = ekf.error_dim();
  };
  const Flight run = fly(o);
  const StateEstimate& e = run.samples.back().estimate;
  EXPECT_EQ(dim, kCalibratedDim);
  const Eigen::Matrix<double, 7, 1> sigma = variance.cwiseSqrt();
  Eigen::Matrix<double, 7, 1> error;
  error[0] = e.scale - kScale;
  error.segment<3>(1) = e.p_BS - kPBS;
  const Eigen::AngleAxisd aa(e.q_BS.conjugate() * kQBS);
  error.segment<3>(4) = aa.angle() * aa.axis();
  EXPECT_LT(sigma[0], 0.005 * kScale);
  EXPECT_LT(sigma.segment<3>(1).maxCoeff(), 0.01);
  EXPECT_LT(sigma.segment<3>(4).maxCoeff(), 0.2 * kPi / 180.0);
  for (int i = 0; i < 7; ++i) EXPECT_LT(std::abs(error[i]), 3.5 * sigma[i]) << "component " << i;
  EXPECT_NEAR(e.scale, kScale, 0.01 * kScale);
  EXPECT_LT((e.p_W - run.samples.back().truth.p_W).norm(), 0.02);
  std::printf("[ stats    ] calibration after 10 s: scale %.4f (true %.2f, sigma %.4f), p_BS error "
              "%.1f %.1f %.1f mm (sigma %.1f %.1f %.1f), R_BS error %.3f deg\n",
              e.scale, kScale, sigma[0], 1e3 * error[1], 1e3 * error[2], 1e3 * error[3],
              1e3 * sigma[1], 1e3 * sigma[2], 1e3 * sigma[3], aa.angle() * 180.0 / kPi);
}

}  // namespace
}  // namespace mavstack::estimation::test
