#pragma once
#include <memory>
#include <string>

#include "mavstack/runtime/component.hpp"
#include "mavstack/sysid/excitation.hpp"

namespace mavstack::sysid {
/// Config of component "excitation" (see deploy/processes/sim_excitation.yaml).
struct ExcitationNodeConfig {
  std::string excitation_file;  // an excitation scenario (deploy/scenarios/excitation.yaml): its axes and thrust
  ExcitationScenario scenario;
  std::string phase{"excitation"};     // the FlightPhase whose start is the excitation's t = 0
  std::string output_suffix{"/excited"};  // writes rate_thrust_command + this (the rate loop's command_suffix)
};
ExcitationNodeConfig load_excitation_node_config(const config::ConfigNode& node);

/// Component "excitation": flies the identification excitation (Sec. III-D, Fig. 5) through the stack.
/// Sits between the outer loop and the rate loop and adds, during the named flight phase, the scenario's
/// rate chirps (excitation_rate_B) and thrust sine to each command; outside it, passes commands through.
/// The outer loop keeps holding position around the excitation.
///   reads:  rate_thrust_command (msg::RateThrustCommand), flight_phase (msg::FlightPhase)
///   writes: rate_thrust_command + output_suffix (msg::RateThrustCommand), same stamps
/// Time is the commands' stamps (lockstep: the same excitation on every run).
std::unique_ptr<runtime::Component> make_excitation_node(const runtime::ComponentContext& context,
                                                         const ExcitationNodeConfig& config);
}  // namespace mavstack::sysid
