// Cost of the EKF hot paths (15-state core, and 22 states with calibration): one propagation,
// one on-time pose update, one delayed update re-propagating 100 ms of 1 kHz IMU. Inputs are
// synthetic (hover-like, small rotation) so that no run is gated out.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "mavstack/estimation/ekf.hpp"

namespace mavstack::estimation {
namespace {

constexpr std::uint64_t kMs = 1000000;
constexpr double kG = 9.81;

ImuInput imu_at(std::uint64_t stamp_ns) {
  const double t = static_cast<double>(stamp_ns) * 1e-9;
  return {stamp_ns, Eigen::Vector3d(0.01 * std::sin(t), 0.02 * std::cos(t), 0.005),
          Eigen::Vector3d(0.01, -0.02, kG)};
}

PoseInput pose_at(std::uint64_t stamp_ns) {
  PoseInput p;
  p.stamp_ns = stamp_ns;
  return p;
}

EkfConfig config(bool calibrated) {
  EkfConfig c;
  c.calibration.enabled = calibrated;
  c.gate_chi2 = 1e12;  // synthetic data: never gate, every update does the full work
  c.max_consecutive_rejections = 1 << 30;
  return c;
}

// 1 s at rest with 20 Hz poses: initialized, buffer full.
std::uint64_t warm_up(PoseImuEkf* ekf) {
  std::uint64_t t = 0;
  for (int ms = 0; ms < 1000; ++ms, t += kMs) {
    ekf->add_imu(imu_at(t));
    if (ms % 50 == 0) ekf->add_pose(pose_at(t));
  }
  return t;
}

void BM_Propagate(benchmark::State& state) {
  PoseImuEkf ekf(config(state.range(0) != 0));
  std::uint64_t t = warm_up(&ekf);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ekf.add_imu(imu_at(t)));
    t += kMs;
    if (++k == 20000) {  // long runs: a pose now and then keeps the covariance bounded
      state.PauseTiming();
      ekf.add_pose(pose_at(t - kMs));
      k = 0;
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_Propagate)->Arg(0)->Arg(1)->ArgName("calibrated");

// On-time pose: stamp == latest IMU stamp, no re-propagation.
void BM_UpdateOnTime(benchmark::State& state) {
  PoseImuEkf ekf(config(state.range(0) != 0));
  std::uint64_t t = warm_up(&ekf);
  for (auto _ : state) {
    state.PauseTiming();
    ekf.add_imu(imu_at(t));
    state.ResumeTiming();
    benchmark::DoNotOptimize(ekf.add_pose(pose_at(t)));
    t += kMs;
  }
}
BENCHMARK(BM_UpdateOnTime)->Arg(0)->Arg(1)->ArgName("calibrated");

// One IMU step plus one on-time pose without pausing the timer (Pause/ResumeTiming cost a few
// hundred ns themselves): update cost = this - BM_Propagate.
void BM_PropagateAndUpdate(benchmark::State& state) {
  PoseImuEkf ekf(config(state.range(0) != 0));
  std::uint64_t t = warm_up(&ekf);
  for (auto _ : state) {
    ekf.add_imu(imu_at(t));
    benchmark::DoNotOptimize(ekf.add_pose(pose_at(t)));
    t += kMs;
  }
}
BENCHMARK(BM_PropagateAndUpdate)->Arg(0)->Arg(1)->ArgName("calibrated");

// Pose stamped 100 ms in the past: update at its stamp, then 100 propagations from the buffer
// (the poses stored in between are re-applied too, as in flight).
void BM_UpdateDelayed100ms(benchmark::State& state) {
  PoseImuEkf ekf(config(state.range(0) != 0));
  std::uint64_t t = warm_up(&ekf);
  for (auto _ : state) {
    state.PauseTiming();
    ekf.add_imu(imu_at(t));
    state.ResumeTiming();
    benchmark::DoNotOptimize(ekf.add_pose(pose_at(t - 100 * kMs)));
    t += kMs;
  }
}
BENCHMARK(BM_UpdateDelayed100ms)->Arg(0)->Arg(1)->ArgName("calibrated");

}  // namespace
}  // namespace mavstack::estimation

// `ekf_bench --fixed-calls N propagate|update|delayed [calibrated]`: after the warm-up, N IMU
// steps, each followed by nothing, an on-time pose or a pose 100 ms old. For instruction counts
// under valgrind --tool=callgrind --toggle-collect=<add_imu or add_pose>; the difference between
// N and 0 calls is N times the cost of one (see docs/BENCHMARKS.md, estimator).
int main(int argc, char** argv) {
  using namespace mavstack::estimation;
  if (argc >= 4 && std::string(argv[1]) == "--fixed-calls") {
    const int n = std::stoi(argv[2]);
    const std::string kind = argv[3];
    PoseImuEkf ekf(config(argc >= 5 && std::string(argv[4]) == "calibrated"));
    std::uint64_t t = warm_up(&ekf);
    for (int i = 0; i < n; ++i, t += kMs) {
      ekf.add_imu(imu_at(t));
      if (kind == "update") ekf.add_pose(pose_at(t));
      if (kind == "delayed") ekf.add_pose(pose_at(t - 100 * kMs));
    }
    return ekf.estimate().p_W.allFinite() ? 0 : 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
