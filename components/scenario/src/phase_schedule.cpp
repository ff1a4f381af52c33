#include "mavstack/scenario/phase_schedule.hpp"

#include <cassert>

namespace mavstack::scenario {
namespace {
constexpr std::uint64_t kNsPerS = 1'000'000'000ull;
constexpr std::uint64_t kLateMarginNs = 100'000'000ull;  // closer than this to the start is too late
constexpr std::uint64_t kLateStartNs = 500'000'000ull;   // a late first phase starts this long after truth

std::uint64_t to_ns(double seconds) { return static_cast<std::uint64_t>(seconds * 1e9); }
}  // namespace

FirstPhaseStart first_phase_start(std::uint64_t state_ok_ns, std::uint64_t truth_ns) {
  FirstPhaseStart s;
  s.start_ns = (state_ok_ns / kNsPerS + kFirstPhaseLeadS + 1) * kNsPerS;
  if (truth_ns + kLateMarginNs >= s.start_ns) {
    s.start_ns = truth_ns + kLateStartNs;
    s.late = true;
  }
  return s;
}

PhaseSchedule::PhaseSchedule(std::vector<Phase> phases, std::uint64_t first_start_ns)
    : phases_(std::move(phases)), next_start_ns_(first_start_ns) {
  assert(!phases_.empty());
  windows_.reserve(phases_.size());
}

const Phase& PhaseSchedule::next() const {
  assert(!done());
  return phases_[windows_.size()];
}

const PhaseWindow& PhaseSchedule::hold() {
  assert(!next().request);
  const std::uint64_t start = next_start_ns_;
  return add(start, start + to_ns(next().duration_s), 0);
}

const PhaseWindow& PhaseSchedule::fly(std::uint64_t trajectory_start_ns, double duration_s) {
  assert(next().request);
  motion_end_ns_ = trajectory_start_ns + to_ns(duration_s);
  return add(trajectory_start_ns, motion_end_ns_ + to_ns(next().duration_s), next_request_id());
}

const PhaseWindow& PhaseSchedule::add(std::uint64_t start_ns, std::uint64_t end_ns, std::uint64_t request_id) {
  PhaseWindow w;
  w.index = windows_.size();
  w.name = phases_[w.index].name;
  w.start_ns = start_ns;
  w.end_ns = end_ns;
  w.request_id = request_id;
  windows_.push_back(std::move(w));
  next_start_ns_ = end_ns;
  return windows_.back();
}
}  // namespace mavstack::scenario
