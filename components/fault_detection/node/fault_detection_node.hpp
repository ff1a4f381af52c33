#pragma once
#include <memory>
#include <string>

#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/fault_detection/rotor_fdi.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::fault_detection {
/// Config of component "rotor_fault_detector": the vehicle file (A, k, limits, motor time constants,
/// inertia), relative to the file that names it, and optional `detector:` keys of RotorFdiConfig.
struct FaultDetectionNodeConfig {
  std::string vehicle_file;
  allocation::AllocationSetup setup;
  RotorFdiConfig detector;
};
FaultDetectionNodeConfig load_fault_detection_node_config(const config::ConfigNode& node);

/// Component "rotor_fault_detector": DDS wrapper around RotorFdi.
///   reads:  imu, rotor_speeds (measured), rotor_command (commanded)
///   writes: rotor_failures (msg::RotorFailureSet, latched), once per newly isolated rotor
/// Not part of the lockstep chain: nobody waits for it, and the allocator applies a failure set before
/// its next allocation. The status counts detections and carries the nominal margin statistics.
std::unique_ptr<runtime::Component> make_fault_detection_node(const runtime::ComponentContext& context,
                                                              const FaultDetectionNodeConfig& config);
}  // namespace mavstack::fault_detection
