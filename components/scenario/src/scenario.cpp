#include "mavstack/scenario/scenario.hpp"

#include <filesystem>

#include "mavstack/config/config_node.hpp"
#include "mavstack/runtime/lockstep.hpp"
#include "mavstack/sim/sim_config.hpp"
#include "mavstack/trajectory/trajectory_request_config.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::scenario {
Scenario load_scenario(const config::ConfigNode& root) {
  root.reject_unknown_keys({"scenario", "phases"});
  const config::ConfigNode head = root.child("scenario");
  head.reject_unknown_keys({"name", "deployment", "timeout_s", "vehicle", "seed", "clock", "lockstep", "sim", "set"});
  Scenario s;
  s.name = head.read_required<std::string>("name");
  head.check(!s.name.empty() && s.name.size() <= 64, "name", "must be 1 to 64 characters (FlightPhase.scenario)");
  s.deployment = head.resolve_path(head.read_required<std::string>("deployment"));
  head.read_optional("timeout_s", &s.timeout_s);
  head.check(s.timeout_s > 0.0, "timeout_s", "must be > 0");
  if (head.has("vehicle")) {
    s.vehicle = std::filesystem::absolute(head.resolve_path(head.read_required<std::string>("vehicle"))).string();
    vehicle::load_vehicle_file(s.vehicle);  // a bad vehicle is this file's error, before anything starts
  }
  if (head.has("seed")) s.seed = head.read_required<std::uint64_t>("seed");
  // The clock and the lockstep settings, validated here so that their errors name this file and line.
  runtime::ClockSettings clock;
  runtime::read_clock_settings(head, &clock);
  if (head.has("clock")) s.clock = runtime::to_string(clock.mode);
  if (head.has("lockstep")) s.lockstep = head.child("lockstep").to_flow_yaml();
  if (head.has("sim")) {
    // Validated here, over the defaults, so that its errors name this file and line.
    sim::load_sim_config(head.child("sim"));
    s.sim_yaml = head.child("sim").to_flow_yaml();
  }
  if (head.has("set")) s.sets = head.read_required<std::vector<std::string>>("set");
  const config::ConfigNode list = root.child("phases");
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a non-empty list of phases");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const config::ConfigNode p = list.at(i);
    p.reject_unknown_keys({"name", "trajectory", "hover_s", "settle_s"});
    Phase ph;
    ph.name = p.read_required<std::string>("name");
    p.check(!ph.name.empty() && ph.name.size() <= 64, "name", "must be 1 to 64 characters (FlightPhase.name)");
    p.check(p.has("trajectory") != p.has("hover_s"), "trajectory", "a phase has either trajectory or hover_s");
    if (p.has("trajectory")) {
      ph.request = trajectory::load_trajectory_request(
          config::ConfigNode::load_file(p.resolve_path(p.read_required<std::string>("trajectory"))));
      p.read_optional("settle_s", &ph.duration_s);
      p.check(ph.duration_s >= 0.0, "settle_s", "must be >= 0");
    } else {
      ph.duration_s = p.read_required<double>("hover_s");
      p.check(ph.duration_s > 0.0, "hover_s", "must be > 0");
    }
    s.phases.push_back(std::move(ph));
  }
  return s;
}
}  // namespace mavstack::scenario
