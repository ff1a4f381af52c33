// One allocation (Eq. 17 plus saturation handling) on the FireFly hexa_x, per case.
#include <benchmark/benchmark.h>

#include "bench/bench_cases.hpp"

namespace mavstack::allocation::bench {
namespace {

void allocate(benchmark::State& state, const Case& c) {
  const Allocator allocator = firefly_allocator(c.rotor_1_failed);
  Eigen::Vector4d u_i = c.u_i;
  for (auto _ : state) {
    benchmark::DoNotOptimize(u_i);
    AllocationResult result = allocator.allocate(u_i);
    benchmark::DoNotOptimize(result);
  }
}

BENCHMARK_CAPTURE(allocate, feasible, kCases[0]);
BENCHMARK_CAPTURE(allocate, saturated, kCases[1]);
BENCHMARK_CAPTURE(allocate, failed_rotor, kCases[2]);

}  // namespace
}  // namespace mavstack::allocation::bench

BENCHMARK_MAIN();
