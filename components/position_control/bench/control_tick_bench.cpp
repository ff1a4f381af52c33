// One 1 kHz control tick: outer-loop update (with trajectory sampling, D = 10, 10 segments), rate-loop
// update and allocation (Eq. 17) on the FireFly hexa_x, and each part alone.
//   control_tick_bench                    Google Benchmark timings
//   control_tick_bench --callgrind N      N ticks only, for valgrind --tool=callgrind
//                                         --toggle-collect='*run_ticks*' (Ir / N per tick)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/position_control/inversion_controller.hpp"
#include "mavstack/rate_control/command_watchdog.hpp"
#include "mavstack/rate_control/rate_controller.hpp"
#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace {
using namespace mavstack;
constexpr int kDegree = 10;
constexpr int kSegments = 10;
constexpr double kSegmentS = 1.0;
constexpr std::uint64_t kTickNs = 1'000'000;  // 1 kHz
constexpr int kTicksPerPass = static_cast<int>(kSegments * kSegmentS * 1000.0);
constexpr double kG = 9.81;

// Smooth random segments (coefficient k ~ U(-1, 1) / k!), seeded: the same work every run.
trajectory::PiecewisePolynomial make_trajectory() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<trajectory::Segment> segs(kSegments);
  for (auto& s : segs) {
    s.duration_s = kSegmentS;
    s.coefficients.resize(4, kDegree + 1);
    double f = 1.0;
    for (int k = 0; k <= kDegree; ++k) {
      if (k > 0) f *= k;
      for (int a = 0; a < 4; ++a) s.coefficients(a, k) = u(rng) / f;
    }
  }
  return trajectory::PiecewisePolynomial(segs);
}

// A tick's inputs: the state near the reference (flat attitude, 2 cm offset), a gyro reading.
struct Tick {
  position_control::ControllerState state;
  Eigen::Vector3d w_meas_B;
};

std::vector<Tick> make_ticks(const trajectory::PiecewisePolynomial& poly) {
  std::vector<Tick> ticks(kTicksPerPass);
  for (int i = 0; i < kTicksPerPass; ++i) {
    const trajectory::FlatState f = poly.sample(i * 1e-3);
    Tick& t = ticks[static_cast<std::size_t>(i)];
    t.state.p_W = f.p_W + Eigen::Vector3d(0.02, -0.01, 0.01);
    t.state.v_W = f.v_W;
    t.state.a_W = f.a_W;
    const Eigen::Vector3d z_B = (f.a_W + Eigen::Vector3d(0, 0, kG)).normalized();
    const Eigen::Vector3d y_C(-std::sin(f.yaw), std::cos(f.yaw), 0.0);
    const Eigen::Vector3d x_B = y_C.cross(z_B).normalized();
    Eigen::Matrix3d R;
    R << x_B, z_B.cross(x_B), z_B;
    t.state.q_WB = Eigen::Quaterniond(R);
    t.w_meas_B = Eigen::Vector3d(0.05, -0.03, 0.02);  // tracking error added to the command
  }
  return ticks;
}

struct Loop {
  trajectory::PiecewisePolynomial poly = make_trajectory();
  std::vector<Tick> ticks = make_ticks(poly);
  position_control::InversionController outer{position_control::InversionControllerConfig{}};
  rate_control::RateController rate{rate_control::RateControllerConfig{}};
  rate_control::CommandWatchdog watchdog{rate_control::RateControllerConfig{}};
  allocation::Allocator allocator = [] {
    allocation::GeometryRegistry registry;
    allocation::register_builtin_geometries(registry);
    return allocation::make_allocator(
        allocation::load_allocation_file(paths::data_file("vehicles/firefly.yaml"), &registry));
  }();
  std::uint64_t start_ns{1'000'000'000};
  std::uint64_t stamp_ns{1'000'000'000};
  int i{0};

  // Stamps only go forward; each pass over the trajectory moves its start forward.
  position_control::ControllerState next_state() {
    if (i == kTicksPerPass) {
      i = 0;
      start_ns = stamp_ns;
    }
    position_control::ControllerState s = ticks[static_cast<std::size_t>(i)].state;
    s.stamp_ns = stamp_ns;
    return s;
  }
  void advance() {
    ++i;
    stamp_ns += kTickNs;
  }
  position_control::PositionCommand outer_update() {
    const position_control::ControllerState s = next_state();
    return outer.update(s, position_control::ActiveTrajectory{&poly, start_ns});
  }
  rate_control::RateOutput rate_update(const position_control::PositionCommand& c) {
    rate_control::StampedRateCommand latest;
    latest.present = true;
    latest.stamp_ns = stamp_ns;
    latest.command.w_cmd_B = c.w_cmd_B;
    latest.command.thrust = c.thrust;
    const rate_control::CommandSelection sel = watchdog.select(latest, stamp_ns, ticks[static_cast<std::size_t>(i)].state.q_WB);
    // The measured rates track the command with a small error, as in flight; a fixed gyro reading
    // would ask the allocator for angular accelerations the FireFly cannot give (yaw saturates).
    return rate.update(sel.command, c.w_cmd_B + ticks[static_cast<std::size_t>(i)].w_meas_B);
  }
};

void BM_TrajectorySample(benchmark::State& st) {
  const trajectory::PiecewisePolynomial poly = make_trajectory();
  int i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(poly.sample((i++ % kTicksPerPass) * 1e-3));
  }
}
BENCHMARK(BM_TrajectorySample);

void BM_OuterLoopUpdate(benchmark::State& st) {
  Loop loop;
  for (auto _ : st) {
    benchmark::DoNotOptimize(loop.outer_update());
    loop.advance();
  }
}
BENCHMARK(BM_OuterLoopUpdate);

void BM_RateLoopUpdate(benchmark::State& st) {
  Loop loop;
  position_control::PositionCommand c;
  c.w_cmd_B = Eigen::Vector3d(0.3, -0.2, 0.1);
  c.thrust = kG;
  for (auto _ : st) {
    benchmark::DoNotOptimize(loop.rate_update(c));
    loop.advance();
    if (loop.i == kTicksPerPass) loop.i = 0;
  }
}
BENCHMARK(BM_RateLoopUpdate);

void BM_OuterPlusRate(benchmark::State& st) {
  Loop loop;
  for (auto _ : st) {
    const position_control::PositionCommand c = loop.outer_update();
    benchmark::DoNotOptimize(loop.rate_update(c));
    loop.advance();
  }
}
BENCHMARK(BM_OuterPlusRate);

// The whole tick: outer loop -> rate loop -> allocation.
void BM_FullTick(benchmark::State& st) {
  Loop loop;
  for (auto _ : st) {
    const position_control::PositionCommand c = loop.outer_update();
    const rate_control::RateOutput u = loop.rate_update(c);
    benchmark::DoNotOptimize(loop.allocator.allocate(Eigen::Vector4d(u.w_dot_cmd_B.x(), u.w_dot_cmd_B.y(), u.w_dot_cmd_B.z(), u.thrust)));
    loop.advance();
  }
}
BENCHMARK(BM_FullTick);

// The fixed-count driver for callgrind (outside Google Benchmark's adaptive loop): full ticks.
__attribute__((noinline)) double run_ticks(Loop& loop, long n) {
  double sink = 0.0;
  for (long k = 0; k < n; ++k) {
    const position_control::PositionCommand c = loop.outer_update();
    const rate_control::RateOutput u = loop.rate_update(c);
    sink += loop.allocator.allocate(Eigen::Vector4d(u.w_dot_cmd_B.x(), u.w_dot_cmd_B.y(), u.w_dot_cmd_B.z(), u.thrust))
                .rotor_speeds_rad_s[0];
    loop.advance();
  }
  return sink;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--saturation") == 0) {
    // How many ticks of one pass saturate the allocator (those take the LP path).
    Loop loop;
    int saturated = 0;
    for (int k = 0; k < kTicksPerPass; ++k) {
      const position_control::PositionCommand c = loop.outer_update();
      const rate_control::RateOutput u = loop.rate_update(c);
      saturated += loop.allocator.allocate(Eigen::Vector4d(u.w_dot_cmd_B.x(), u.w_dot_cmd_B.y(), u.w_dot_cmd_B.z(), u.thrust)).saturated;
      loop.advance();
    }
    std::printf("%d of %d ticks saturated\n", saturated, kTicksPerPass);
    return 0;
  }
  if (argc == 3 && std::strcmp(argv[1], "--callgrind") == 0) {
    Loop loop;
    run_ticks(loop, 100);  // warm-up outside the counted call: first-call latch and filter start
    const double sink = run_ticks(loop, std::atol(argv[2]));
    return std::isfinite(sink) ? 0 : 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
