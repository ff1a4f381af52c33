// Runs one bench case a fixed number of times, for instruction counts:
//   valgrind --tool=callgrind allocation_callgrind_driver CASE CALLS
// Instructions per call = (Ir at 2 N calls - Ir at N calls) / N, which cancels start-up.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bench/bench_cases.hpp"

int main(int argc, char** argv) {
  using mavstack::allocation::bench::kCases;
  if (argc != 3) {
    std::fprintf(stderr, "usage: allocation_callgrind_driver feasible|saturated|failed_rotor CALLS\n");
    return 2;
  }
  for (const auto& c : kCases) {
    if (std::strcmp(c.name, argv[1]) == 0) {
      const auto allocator = mavstack::allocation::bench::firefly_allocator(c.rotor_1_failed);
      const long calls = std::atol(argv[2]);
      double sink = 0.0;
      for (long i = 0; i < calls; ++i) {
        sink += allocator.allocate(c.u_i).rotor_speeds_rad_s(0);
      }
      std::printf("%s: %ld calls, checksum %g\n", c.name, calls, sink);
      return 0;
    }
  }
  std::fprintf(stderr, "unknown case '%s'\n", argv[1]);
  return 2;
}
