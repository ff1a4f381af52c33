#pragma once
#include <memory>
#include <string>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/runtime/component.hpp"
#include "mavstack/sim/sim_config.hpp"

namespace mavstack::sim {
/// Config of component "plant" (see deploy/processes/plant_*.yaml).
struct PlantNodeConfig {
  std::string vehicle_file;            // vehicle: physics and the geometry plugin the allocator uses
  allocation::AllocationSetup setup;
  SimConfig sim;                       // sim (inline map) or sim_file (path): deploy/sim/default.yaml
  double duration_s{0.0};              // simulated time to run (s); 0: until stopped
  int wait_for_readers{1};             // the stack's imu readers to match before the clock starts
  int wait_for_pose_readers{0};        // ... and pose readers (the estimator: it initializes from the first)
  int wait_for_truth_readers{0};       // ... and ground_truth readers (a scenario runner: nothing missed)
  int extra_readers{0};                // readers outside the deployment (a recorder) added to each count above
  double discovery_timeout_s{15.0};    // ... waited at most this long (wall s)
};
/// @throws config::ConfigError naming file, line and key.
PlantNodeConfig load_plant_node_config(const config::ConfigNode& node);

/// Component "plant": DDS wrapper around Plant.
///   reads:  rotor_command (msg::RotorCommand)
///   writes: imu, pose, rotor_speeds, ground_truth; faults and lockstep timeouts in its status
/// All stamps are the plant's simulated clock (0 at start). The process's clock (ComponentContext) says how
/// it steps. Lockstep: after publishing the samples of step k it waits for the rotor command stamped with
/// step k's IMU stamp, asking for it again by re-sending that IMU sample as runtime/lockstep.hpp describes;
/// only when nothing answers for give_up_s does it count a lockstep timeout and hold the last command. Real
/// time: steps every base period on the wall clock, integrating the measured elapsed time (the plant
/// carries remainders) and counting overruns and the longest stall.
std::unique_ptr<runtime::Component> make_plant_node(const runtime::ComponentContext& context,
                                                    const PlantNodeConfig& config);
}  // namespace mavstack::sim
