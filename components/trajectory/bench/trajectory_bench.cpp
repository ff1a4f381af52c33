// Plan time of the minimum-derivative planner (Sec. IV): fixed times at D = 10 (jerk) and D = 7 (snap,
// the banded min-snap yardstick's problem), and with the time allocation of Eqs. (26)-(27).
// Every problem plans all four axes (x, y, z, yaw) rest-to-rest through a random 3-D path.
#include <benchmark/benchmark.h>

#include <random>

#include "mavstack/trajectory/polynomial_planner.hpp"
#include "mavstack/trajectory/time_allocation.hpp"

namespace {
using namespace mavstack::trajectory;

PlanProblem random_path(int segments, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(-2.0, 2.0);
  std::vector<Eigen::Vector4d> wps{Eigen::Vector4d(0, 0, 2, 0)};
  for (int k = 0; k < segments; ++k) {
    wps.push_back(wps.back() + Eigen::Vector4d(step(rng), step(rng), 0.5 * step(rng), 0.3 * step(rng)));
  }
  return rest_to_rest_problem(wps, std::vector<double>(static_cast<std::size_t>(segments), 1.0));
}

void fixed_times(benchmark::State& state, int degree, Objective objective) {
  const PolynomialPlanner planner(degree, objective);
  const PlanProblem problem = random_path(static_cast<int>(state.range(0)), 7);
  for (auto _ : state) {
    PlanResult r = planner.plan(problem);
    benchmark::DoNotOptimize(r.cost);
  }
  state.SetComplexityN(state.range(0));
}

void BM_FixedTimes_D10_Jerk(benchmark::State& state) { fixed_times(state, 10, Objective::kJerk); }
void BM_FixedTimes_D7_Snap(benchmark::State& state) { fixed_times(state, 7, Objective::kSnap); }

void BM_TimeAllocation_D10_Jerk(benchmark::State& state) {
  const PolynomialPlanner planner(10, Objective::kJerk);
  const PlanProblem problem = random_path(static_cast<int>(state.range(0)), 7);
  const DerivativeLimits limits{{{2.0, 2.5, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}}};
  TimeAllocationReport report;
  for (auto _ : state) {
    PlanResult r = allocate_times(planner, problem, limits, {}, &report);
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["solves"] = report.solves;
  state.counters["min_tightness"] = report.min_tightness;
  state.SetComplexityN(state.range(0));
}

// The unit-interval matrices (long double, once per degree and objective), outside plan().
void BM_PlannerSetup(benchmark::State& state) {
  for (auto _ : state) {
    PolynomialPlanner planner(static_cast<int>(state.range(0)), Objective::kJerk);
    benchmark::DoNotOptimize(&planner);
  }
}
}  // namespace

BENCHMARK(BM_FixedTimes_D10_Jerk)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMicrosecond)->Complexity();
BENCHMARK(BM_FixedTimes_D7_Snap)->RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMicrosecond)->Complexity();
BENCHMARK(BM_TimeAllocation_D10_Jerk)->RangeMultiplier(10)->Range(10, 1000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_PlannerSetup)->Arg(7)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
