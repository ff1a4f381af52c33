#pragma once
// The tracking error of a flown scenario per phase: ground truth against the reference the controller
// flies, as `mav fly` prints it. Pure C++/Eigen; the statistics are the flight report's (ErrorStats).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mavstack/common/error_stats.hpp"
#include "mavstack/scenario/phase_schedule.hpp"
#include "mavstack/trajectory/piecewise_polynomial.hpp"

namespace mavstack::scenario {
struct PhaseMetrics {
  std::string name;
  ErrorStats error;  // p_W(truth) - p_W(reference) over the phase's window (m)
};

/// Counts each ground-truth sample for the phase window it falls in (windows as PhaseSchedule makes them),
/// with error truth - reference. The reference is the latest accepted trajectory that has started at the
/// sample's stamp, held at its end once finished; before the first one, the truth itself (error 0; no
/// window starts before the first trajectory of a scenario that begins with one).
/// Not thread-safe (trajectory sampling keeps a search hint): one caller at a time.
class FlightMetrics {
 public:
  /// One PhaseMetrics per phase, named after it.
  explicit FlightMetrics(const std::vector<Phase>& phases);

  /// A phase's window; samples before it is added are not counted for it.
  void add_window(const PhaseWindow& window);
  /// An accepted trajectory starting at start_ns (absolute, ns); trajectories are added in start order.
  void add_trajectory(const trajectory::PiecewisePolynomial& polynomial, std::uint64_t start_ns);
  /// One ground-truth position p_W (m) at stamp_ns.
  void add_truth(std::uint64_t stamp_ns, const Eigen::Vector3d& p_W);

  /// The reference position at stamp_ns (see the class comment); `truth` before any trajectory started.
  Eigen::Vector3d reference_at(std::uint64_t stamp_ns, const Eigen::Vector3d& truth) const;

  const std::vector<PhaseMetrics>& phases() const { return phases_; }

 private:
  struct Flown {
    trajectory::PiecewisePolynomial polynomial;
    std::uint64_t start_ns;
  };
  std::vector<PhaseMetrics> phases_;
  std::vector<PhaseWindow> windows_;
  std::vector<Flown> flown_;  // in start order
};
}  // namespace mavstack::scenario
