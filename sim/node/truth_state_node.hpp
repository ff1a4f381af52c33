#pragma once
#include <memory>

#include "mavstack/runtime/component.hpp"

namespace mavstack::sim {
struct TruthStateConfig {};
TruthStateConfig load_truth_state_config(const config::ConfigNode& node);

/// Component "truth_state": the simulator's ground truth as a perfect VehicleState, for baselines and for
/// testing the control chain apart from the estimator (the paper's "perfect state" case). Not an
/// estimator: never deploy it with a real vehicle.
///   reads:  ground_truth (msg::GroundTruth); imu (msg::ImuSample): only a lockstep re-send, answered again
///   writes: vehicle_state (msg::VehicleState), zero biases and covariance, STATE_OK; vehicle_state_decimated
std::unique_ptr<runtime::Component> make_truth_state_node(const runtime::ComponentContext& context,
                                                          const TruthStateConfig& config);
}  // namespace mavstack::sim
