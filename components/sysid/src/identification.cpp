#include "mavstack/sysid/identification.hpp"

#include <cmath>

namespace mavstack::sysid {
double quantization_sigma(double rotor_speed_unit_rad_s) {
  // (19): uniform quantization error over one unit has variance unit^2 / 12.
  constexpr double kSigmaPerUnit = 0.28867513459481287;  // 1 / sqrt(12)
  return rotor_speed_unit_rad_s * kSigmaPerUnit;
}

SysidEstimator make_sysid_estimator(const allocation::AllocationSetup& setup, const SysidOptions& options) {
  return SysidEstimator(setup.geometry->allocation_matrix(), quantization_sigma(setup.vehicle.rotor_speed_unit_rad_s),
                        options);
}

OfflineIdentification::OfflineIdentification(const allocation::AllocationSetup& setup, const SysidOptions& options)
    : estimator_(make_sysid_estimator(setup, options)) {}

void OfflineIdentification::add_rotor_speeds(std::uint64_t stamp_ns, const RotorVector& speeds_rad_s) {
  pairer_.add_rotor_speeds(stamp_ns, speeds_rad_s);
}

void OfflineIdentification::add_imu(std::uint64_t stamp_ns, const Eigen::Vector3d& w_B, const Eigen::Vector3d& f_B) {
  if (auto s = pairer_.add_imu(stamp_ns, w_B, f_B)) estimator_.add(*s);
}
}  // namespace mavstack::sysid
