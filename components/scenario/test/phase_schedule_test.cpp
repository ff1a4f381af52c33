// The phase schedule: windows in simulated time from given trajectory starts and durations.
#include <gtest/gtest.h>

#include "mavstack/scenario/phase_schedule.hpp"

namespace mavstack::scenario {
namespace {
constexpr std::uint64_t kS = 1'000'000'000ull;
constexpr std::uint64_t kMs = 1'000'000ull;

Phase trajectory_phase(const std::string& name, double settle_s) {
  Phase p;
  p.name = name;
  p.request = trajectory::TrajectoryRequest{};
  p.duration_s = settle_s;
  return p;
}

Phase hover_phase(const std::string& name, double hover_s) {
  Phase p;
  p.name = name;
  p.duration_s = hover_s;
  return p;
}

// The first phase starts on the whole second floor(t_ok) + 3 s: 2.5 s after an ok state at 0.5 s, 3 s after
// one at 1.0 s, the same for every t_ok in [1, 2) (the deterministic start of a lockstep flight).
TEST(FirstPhaseStart, WholeSecondAfterTheLead) {
  EXPECT_EQ(first_phase_start(500 * kMs, 600 * kMs).start_ns, 3 * kS);
  EXPECT_EQ(first_phase_start(1 * kS, 1 * kS).start_ns, 4 * kS);
  EXPECT_EQ(first_phase_start(1 * kS + 999 * kMs, 2 * kS).start_ns, 4 * kS);
  EXPECT_FALSE(first_phase_start(1 * kS, 3 * kS).late);
}

// Ground truth within 0.1 s of that start (a slow start in real time): 0.5 s after the truth, flagged late.
TEST(FirstPhaseStart, LateStartMovesAfterTruth) {
  const FirstPhaseStart s = first_phase_start(500 * kMs, 2 * kS + 900 * kMs);
  EXPECT_TRUE(s.late);
  EXPECT_EQ(s.start_ns, 3 * kS + 400 * kMs);
}

// takeoff (trajectory 4 s, settle 1 s), hover 2 s, land (trajectory 3 s, settle 0.5 s) from t = 3 s: each
// window starts where the last ended (a trajectory where the service started it), the next request may go
// out once the previous motion ended, request ids are index + 1, hovers have none.
TEST(PhaseSchedule, WindowsFollowTrajectoriesAndHovers) {
  PhaseSchedule schedule({trajectory_phase("takeoff", 1.0), hover_phase("hover", 2.0), trajectory_phase("land", 0.5)},
                         3 * kS);
  ASSERT_FALSE(schedule.done());
  EXPECT_EQ(schedule.next().name, "takeoff");
  EXPECT_EQ(schedule.next_request_id(), 1u);
  EXPECT_EQ(schedule.next_start_ns(), 3 * kS);
  EXPECT_EQ(schedule.motion_end_ns(), 0u);  // nothing moving yet: the first request goes out at once

  const PhaseWindow takeoff = schedule.fly(3 * kS, 4.0);
  EXPECT_EQ(takeoff.index, 0u);
  EXPECT_EQ(takeoff.name, "takeoff");
  EXPECT_EQ(takeoff.start_ns, 3 * kS);
  EXPECT_EQ(takeoff.end_ns, 8 * kS);  // 3 + 4 s motion + 1 s settle
  EXPECT_EQ(takeoff.request_id, 1u);
  EXPECT_EQ(schedule.motion_end_ns(), 7 * kS);

  const PhaseWindow hover = schedule.hold();
  EXPECT_EQ(hover.start_ns, 8 * kS);
  EXPECT_EQ(hover.end_ns, 10 * kS);
  EXPECT_EQ(hover.request_id, 0u);
  EXPECT_EQ(schedule.motion_end_ns(), 7 * kS);  // land's request may be sent during the hover

  EXPECT_EQ(schedule.next_request_id(), 3u);
  EXPECT_EQ(schedule.next_start_ns(), 10 * kS);  // land's request is stamped here
  // The service started it 1 ms late: the window follows the trajectory, not the request.
  const PhaseWindow land = schedule.fly(10 * kS + kMs, 3.0);
  EXPECT_EQ(land.start_ns, 10 * kS + kMs);
  EXPECT_EQ(land.end_ns, 13 * kS + kMs + 500 * kMs);
  EXPECT_TRUE(schedule.done());
  EXPECT_EQ(schedule.next_start_ns(), land.end_ns);  // the flight ends with the last window
  ASSERT_EQ(schedule.windows().size(), 3u);
  EXPECT_EQ(schedule.windows()[2].name, "land");
}

// A trajectory without settle time ends its window with its motion; the next phase starts right there.
TEST(PhaseSchedule, ZeroSettleEndsWithTheMotion) {
  PhaseSchedule schedule({trajectory_phase("a", 0.0), trajectory_phase("b", 0.0)}, 5 * kS);
  const PhaseWindow a = schedule.fly(5 * kS, 2.25);
  EXPECT_EQ(a.end_ns, 7 * kS + 250 * kMs);
  EXPECT_EQ(schedule.motion_end_ns(), a.end_ns);
  EXPECT_EQ(schedule.next_start_ns(), a.end_ns);
}
}  // namespace
}  // namespace mavstack::scenario
