#pragma once
// When each phase of a scenario flies, in simulated time: the phase windows `mav fly` publishes as
// FlightPhase and measures its errors in. Pure C++: the DDS requests and replies stay in the tool.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mavstack/scenario/scenario.hpp"

namespace mavstack::scenario {
/// A phase's window [start_ns, end_ns) in simulated time.
struct PhaseWindow {
  std::size_t index{0};  // in the scenario
  std::string name;
  std::uint64_t start_ns{0}, end_ns{0};
  std::uint64_t request_id{0};  // its trajectory request (index + 1); 0 for a hover
};

/// Lead between the estimator's first ok state and the first phase (s).
inline constexpr std::uint64_t kFirstPhaseLeadS = 2;

struct FirstPhaseStart {
  std::uint64_t start_ns{0};
  bool late{false};  // the lead had already passed: start moved to truth_ns + 0.5 s, not deterministic
};

/// The first phase's start: the whole second floor(state_ok) + kFirstPhaseLeadS + 1 s after the
/// estimator's first ok state (whole: a best-effort reader may miss the first ok states), a point in
/// simulated time that makes two lockstep flights of one scenario the same flight, whatever the
/// deployment. If ground truth (truth_ns) is already within 0.1 s of it (slow start in real time), the
/// first phase starts 0.5 s after truth_ns instead and `late` is set.
FirstPhaseStart first_phase_start(std::uint64_t state_ok_ns, std::uint64_t truth_ns);

/// The phases' windows, one phase after the other, fixed in simulated time so that a lockstep flight does
/// not depend on how fast the ground station reacts: each trajectory request is stamped with its phase's
/// start (the trajectory service starts the trajectory there) and sent once the previous trajectory has
/// finished moving (truth past motion_end_ns()), i.e. during the previous phase's settle or hover time.
/// A trajectory phase's window runs from the trajectory's start to the end of its motion plus settle_s, a
/// hover's for hover_s from its start; the next phase starts where the last window ends.
class PhaseSchedule {
 public:
  /// @pre `phases` is not empty.
  PhaseSchedule(std::vector<Phase> phases, std::uint64_t first_start_ns);

  bool done() const { return windows_.size() == phases_.size(); }
  /// The phase to schedule next. @pre !done().
  const Phase& next() const;
  std::size_t next_index() const { return windows_.size(); }
  /// The next phase's trajectory request id (index + 1).
  std::uint64_t next_request_id() const { return windows_.size() + 1; }
  /// Where the next phase starts: the end of the last window (once done, the end of the flight).
  std::uint64_t next_start_ns() const { return next_start_ns_; }
  /// End of the last trajectory's motion (0 before the first): the next request is sent after it.
  std::uint64_t motion_end_ns() const { return motion_end_ns_; }

  /// Schedules the next phase, a hover: [next_start, next_start + hover_s). @pre it is a hover phase.
  const PhaseWindow& hold();
  /// Schedules the next phase, a trajectory phase whose request was accepted: the trajectory starts at
  /// trajectory_start_ns and moves for duration_s, the window is [start, start + duration + settle_s).
  /// @pre it is a trajectory phase.
  const PhaseWindow& fly(std::uint64_t trajectory_start_ns, double duration_s);

  const std::vector<PhaseWindow>& windows() const { return windows_; }

 private:
  const PhaseWindow& add(std::uint64_t start_ns, std::uint64_t end_ns, std::uint64_t request_id);

  std::vector<Phase> phases_;
  std::vector<PhaseWindow> windows_;
  std::uint64_t next_start_ns_;
  std::uint64_t motion_end_ns_{0};
};
}  // namespace mavstack::scenario
