// Every component type built into mavstack, registered explicitly: greppable, and nothing can be
// dropped by the linker as self-registering static objects can be.
#include "mavstack/builtin/builtin.hpp"

#include "allocation_node.hpp"
#include "demo_nodes.hpp"
#include "estimation_node.hpp"
#include "excitation_node.hpp"
#include "fault_detection_node.hpp"
#include "mavstack/estimation/ekf_config.hpp"
#include "mavstack/position_control/inversion_controller_config.hpp"
#include "mavstack/rate_control/rate_controller_config.hpp"
#include "position_control_node.hpp"
#include "plant_node.hpp"
#include "rate_control_node.hpp"
#include "sysid_node.hpp"
#include "truth_state_node.hpp"
#include "mavstack/trajectory/trajectory_request_config.hpp"
#include "trajectory_service_node.hpp"

namespace mavstack::runtime {
void register_builtin_components(ComponentRegistry& registry) {
  registry.add("demo_source", "synthetic 1 kHz ImuSample source (demo, benchmarks)",
               &demo::load_demo_source_config, &demo::make_demo_source);
  registry.add("latency_monitor", "rate, losses and latency of any stamped topic",
               &demo::load_latency_monitor_config, &demo::make_latency_monitor);
  registry.add("estimator", "error-state EKF, IMU + delayed pose, Sec. II-A (imu, pose -> vehicle_state)",
               &estimation::load_estimation_node_config, &estimation::make_estimation_node);
  registry.add("position_controller", "inversion-based outer loop, Eqs. 8-14 (vehicle_state -> rate_thrust_command)",
               &position_control::load_inversion_controller_config, &position_control::make_position_control_node);
  registry.add("rate_controller", "proportional body-rate loop (imu -> angular_accel_thrust)",
               &rate_control::load_rate_control_node_config, &rate_control::make_rate_control_node);
  registry.add("allocator", "control allocation, Eq. 17 (angular_accel_thrust -> rotor_command)",
               &allocation::load_allocation_node_config, &allocation::make_allocation_node);
  registry.add("rotor_fault_detector", "rotor failure detection and isolation (imu, rotor_speeds, rotor_command -> rotor_failures)",
               &fault_detection::load_fault_detection_node_config, &fault_detection::make_fault_detection_node);
  registry.add("trajectory_service", "minimum-derivative trajectory planning, Sec. IV (trajectory_request -> trajectory)",
               &trajectory::load_trajectory_service_config, &trajectory::make_trajectory_service_node);
  registry.add("plant", "multicopter plant simulator, lockstep or real time (rotor_command -> imu, pose, ...)",
               &sim::load_plant_node_config, &sim::make_plant_node);
  registry.add("truth_state", "simulator ground truth as a perfect vehicle_state (baselines, tests; not an estimator)",
               &sim::load_truth_state_config, &sim::make_truth_state_node);
  registry.add("sysid", "parameter identification, Sec. III-D, Eqs. 18-21 (imu, rotor_speeds -> lumped vehicle file)",
               &sysid::load_sysid_node_config, &sysid::make_sysid_node);
  registry.add("excitation", "identification excitation, Sec. III-D / Fig. 5 (rate_thrust_command -> rate_thrust_command/excited)",
               &sysid::load_excitation_node_config, &sysid::make_excitation_node);
}
}  // namespace mavstack::runtime

namespace mavstack::runtime {
const ComponentRegistry& builtin_registry() {
  static const ComponentRegistry registry = [] {
    ComponentRegistry r;
    register_builtin_components(r);
    return r;
  }();
  return registry;
}
}  // namespace mavstack::runtime
