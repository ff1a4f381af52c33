#pragma once
// Statistics of an error vector over a set of samples: the tracking errors of `mav fly` (components/scenario)
// and of the flight report (components/report), computed by this one implementation.
#include <Eigen/Core>
#include <cstdint>

namespace mavstack {
/// RMS and maximum of an error vector over a set of samples, in 3-D and per axis (m).
struct ErrorStats {
  std::uint64_t samples{0};
  Eigen::Vector3d sum_sq{Eigen::Vector3d::Zero()};  // per axis sum of e^2 (m^2)
  double max_m{0.0};                                // max |e|
  Eigen::Vector3d max_axis_m{Eigen::Vector3d::Zero()};  // per axis max |e_i|
  std::uint64_t first_ns{0}, last_ns{0};                // stamps of the first and last sample

  void add(std::uint64_t stamp_ns, const Eigen::Vector3d& error);
  double rms_m() const;               // sqrt(mean |e|^2); 0 without samples
  Eigen::Vector3d rms_axis_m() const;  // sqrt(mean e_i^2) per axis; 0 without samples
  double duration_s() const;          // last - first sample stamp (s)
};
}  // namespace mavstack
