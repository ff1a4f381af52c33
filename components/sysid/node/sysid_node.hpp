#pragma once
#include <memory>
#include <string>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/runtime/component.hpp"
#include "mavstack/sysid/sysid_estimator.hpp"

namespace mavstack::sysid {
/// Config of component "sysid" (see deploy/sysid/sysid.yaml); paths relative to the file naming them.
struct SysidNodeConfig {
  std::string vehicle_file;            // geometry -> A of Eq. 15, c_m of Eq. 19, limits copied to the output
  allocation::AllocationSetup setup;
  std::string output_file;             // identified lumped vehicle file, written on stop
  SysidOptions options;
  double report_period_s{1.0};         // log the estimates every this much sample time (s), > 0
  double max_duration_s{300.0};        // stop adding samples after this much estimation time (bounded memory) (s), > 0
  double max_pair_age_s{0.005};        // an IMU sample pairs with rotor speeds at most this far apart (s), > 0
};
SysidNodeConfig load_sysid_node_config(const config::ConfigNode& node);

/// Component "sysid": identification of k = [k_wx k_wy k_wz k_T] (Sec. III-D, Eqs. 18-21).
///   reads:  imu (msg::ImuSample), rotor_speeds (msg::RotorSpeeds)
///   writes: nothing on DDS; the lumped vehicle file `output` on stop
/// The rotor_speeds reader hands the latest speeds to the imu reader's thread, the only caller of the
/// core (one estimator step per IMU sample). Logs every estimate with its std and convergence time
/// every report_period_s and on stop.
std::unique_ptr<runtime::Component> make_sysid_node(const runtime::ComponentContext& context,
                                                    const SysidNodeConfig& config);
}  // namespace mavstack::sysid
