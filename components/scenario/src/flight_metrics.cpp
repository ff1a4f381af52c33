#include "mavstack/scenario/flight_metrics.hpp"

#include <cassert>

namespace mavstack::scenario {
FlightMetrics::FlightMetrics(const std::vector<Phase>& phases) {
  for (const Phase& p : phases) phases_.push_back(PhaseMetrics{p.name, {}});
}

void FlightMetrics::add_window(const PhaseWindow& window) {
  assert(window.index < phases_.size());
  windows_.push_back(window);
}

void FlightMetrics::add_trajectory(const trajectory::PiecewisePolynomial& polynomial, std::uint64_t start_ns) {
  flown_.push_back(Flown{polynomial, start_ns});
}

Eigen::Vector3d FlightMetrics::reference_at(std::uint64_t stamp_ns, const Eigen::Vector3d& truth) const {
  for (auto it = flown_.rbegin(); it != flown_.rend(); ++it) {
    if (stamp_ns >= it->start_ns) return it->polynomial.sample(static_cast<double>(stamp_ns - it->start_ns) * 1e-9).p_W;
  }
  return truth;
}

void FlightMetrics::add_truth(std::uint64_t stamp_ns, const Eigen::Vector3d& p_W) {
  for (const PhaseWindow& w : windows_) {
    if (stamp_ns >= w.start_ns && stamp_ns < w.end_ns) {
      phases_[w.index].error.add(stamp_ns, p_W - reference_at(stamp_ns, p_W));
      return;
    }
  }
}
}  // namespace mavstack::scenario
