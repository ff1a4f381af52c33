#include "mavstack/common/error_stats.hpp"

#include <algorithm>
#include <cmath>

namespace mavstack {
void ErrorStats::add(std::uint64_t stamp_ns, const Eigen::Vector3d& error) {
  if (samples++ == 0) first_ns = stamp_ns;
  last_ns = stamp_ns;
  sum_sq += error.cwiseAbs2();
  max_m = std::max(max_m, error.norm());
  max_axis_m = max_axis_m.cwiseMax(error.cwiseAbs());
}

double ErrorStats::rms_m() const { return samples ? std::sqrt(sum_sq.sum() / static_cast<double>(samples)) : 0.0; }

Eigen::Vector3d ErrorStats::rms_axis_m() const {
  return samples ? Eigen::Vector3d((sum_sq / static_cast<double>(samples)).cwiseSqrt()) : Eigen::Vector3d::Zero();
}

double ErrorStats::duration_s() const { return static_cast<double>(last_ns - first_ns) * 1e-9; }
}  // namespace mavstack
