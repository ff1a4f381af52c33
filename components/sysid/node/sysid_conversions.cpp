#include "sysid_conversions.hpp"

#include <cmath>

namespace mavstack::sysid {
std::optional<RotorVector> to_core(const msg::RotorSpeeds& m) {
  const int count = m.rotor_count();
  if (count < 1 || count > kMaxRotors || !(m.speed_unit_rad_s() > 0.0) || !std::isfinite(m.speed_unit_rad_s())) {
    return std::nullopt;
  }
  RotorVector n(count);
  for (int i = 0; i < count; ++i) {
    n[i] = static_cast<double>(m.speed_raw()[static_cast<std::size_t>(i)]) * m.speed_unit_rad_s();
  }
  return n;
}
}  // namespace mavstack::sysid
