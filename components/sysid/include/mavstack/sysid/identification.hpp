#pragma once
// The identification set-up every user of the estimator shares (the sysid component, `mav sysid` on a
// simulated flight and on a recording, `mav report --vehicle`), and the offline loop over a finished
// flight's samples. Pure C++/Eigen.
#include <cstdint>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/sysid/sysid_estimator.hpp"

namespace mavstack::sysid {
/// sigma_m of Eq. 19: a rotor speed quantized to `rotor_speed_unit_rad_s` has std unit / sqrt(12) (rad/s).
double quantization_sigma(double rotor_speed_unit_rad_s);

/// The estimator of `setup`'s vehicle: A of Eq. 15 from its geometry, sigma_m of Eq. 19 from its rotor
/// speed unit. @throws std::invalid_argument as SysidEstimator does.
SysidEstimator make_sysid_estimator(const allocation::AllocationSetup& setup, const SysidOptions& options);

/// Offline pairing: an IMU sample pairs with rotor speeds at most this far apart (1 ms, one IMU period).
inline constexpr std::uint64_t kOfflinePairAgeNs = 1'000'000;

/// Identification on a finished flight's samples, fed in recording order: each IMU sample is paired with
/// the latest rotor speeds (kOfflinePairAgeNs) and the pair is one estimator step. The same samples give
/// the same estimates, from a recording or straight from the simulator.
class OfflineIdentification {
 public:
  explicit OfflineIdentification(const allocation::AllocationSetup& setup, const SysidOptions& options = {});

  void add_rotor_speeds(std::uint64_t stamp_ns, const RotorVector& speeds_rad_s);
  void add_imu(std::uint64_t stamp_ns, const Eigen::Vector3d& w_B, const Eigen::Vector3d& f_B);

  const SysidEstimator& estimator() const { return estimator_; }
  SysidResult result() const { return estimator_.result(); }

 private:
  SysidEstimator estimator_;
  SamplePairer pairer_{kOfflinePairAgeNs};
};
}  // namespace mavstack::sysid
