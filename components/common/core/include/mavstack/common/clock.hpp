#pragma once
// The only place that reads a clock. Components never call it: they take time from message stamps.
// Sources of time (the plant, drivers, benchmarks, monitors) use it; CLOCK_MONOTONIC is shared by all
// processes of a host, so a stamp written in one process is comparable with now_ns() in another.
#include <cstdint>

namespace mavstack::clock {
std::uint64_t now_ns();  // CLOCK_MONOTONIC
void sleep_until_ns(std::uint64_t t_ns);
}  // namespace mavstack::clock
