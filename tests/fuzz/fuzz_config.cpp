// libFuzzer harness: config files. Byte 0 picks the file kind, the rest is the YAML text, loaded with the
// loader `mav` (or the component) uses for that kind, as a file in the deploy/ folder of that kind so that the
// files it names resolve as they do for the shipped ones. Every loader documents ConfigError as its only
// rejection; anything else (another exception, a crash, a hang, a leak) is a finding. The generic kind also
// asserts that ConfigNode::to_flow_yaml() round-trips: its text loads to a node of the same flow text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "config_kinds.hpp"
#include "fuzz_input.hpp"
#include "mavstack/allocation/allocation_setup.hpp"
#include "mavstack/allocation/geometry_registry.hpp"
#include "mavstack/builtin/builtin.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/estimation/ekf_config.hpp"
#include "mavstack/position_control/inversion_controller_config.hpp"
#include "mavstack/rate_control/rate_controller_config.hpp"
#include "mavstack/runtime/deployment.hpp"
#include "mavstack/runtime/process.hpp"
#include "mavstack/scenario/scenario.hpp"
#include "mavstack/sim/sim_config.hpp"
#include "mavstack/sysid/excitation.hpp"
#include "mavstack/sysid/sysid_config.hpp"
#include "mavstack/trajectory/trajectory_request_config.hpp"

namespace {
using namespace mavstack::fuzz;
using mavstack::config::ConfigError;
using mavstack::config::ConfigNode;

// Conversions of the scalars and sequences below `node`, each allowed to fail with a ConfigError, for the
// first 10,000 nodes: a tree may expand aliases to 1,000,000, and five conversions (most of them throwing)
// per node would be this walk's cost, not the loader's.
void walk(const ConfigNode& node, int depth, int* budget) {
  if (depth > 70) std::abort();  // load_string caps nesting at 64
  if (--*budget < 0) return;
  auto attempt = [](auto&& f) {
    try {
      f();
    } catch (const ConfigError&) {
    }
  };
  if (node.is_map()) {
    for (const std::string& key : node.keys()) walk(node.child(key), depth + 1, budget);
  } else if (node.is_sequence()) {
    attempt([&] { node.as<std::vector<double>>(); });
    attempt([&] { node.as<Eigen::Vector3d>(); });
    attempt([&] { node.as<Eigen::Matrix3d>(); });
    for (std::size_t i = 0; i < node.size(); ++i) walk(node.at(i), depth + 1, budget);
  } else {
    attempt([&] { node.as<double>(); });
    attempt([&] { node.as<int>(); });
    attempt([&] { node.as<std::uint64_t>(); });
    attempt([&] { node.as<bool>(); });
    attempt([&] { node.as<std::string>(); });
  }
}

void load(int kind, std::uint8_t sub, const ConfigNode& root) {
  const auto& registry = mavstack::runtime::builtin_registry();
  switch (kind) {
    case kVehicle: {
      mavstack::allocation::GeometryRegistry geometries;
      mavstack::allocation::register_builtin_geometries(geometries);
      mavstack::allocation::load_allocation_setup(root, &geometries);
      break;
    }
    case kProcess: mavstack::runtime::load_process_spec(root, registry); break;
    case kDeployment: mavstack::runtime::load_deployment(root, registry); break;
    case kScenario: mavstack::scenario::load_scenario(root); break;
    case kTrajectoryRequest: mavstack::trajectory::load_trajectory_request(root); break;
    case kTrajectoryService: mavstack::trajectory::load_trajectory_service_config(root); break;
    case kSim: mavstack::sim::load_sim_config(root); break;
    case kRateController: mavstack::rate_control::load_rate_controller_config(root); break;
    case kPositionController: mavstack::position_control::load_inversion_controller_config(root); break;
    case kEstimator: mavstack::estimation::load_ekf_config(root); break;
    case kSysidOptions: mavstack::sysid::load_sysid_options(root); break;
    case kExcitation: mavstack::sysid::load_excitation_scenario(root); break;
    case kComponentConfig: {
      const auto& entries = registry.entries();
      entries[sub % entries.size()].load(root);
      break;
    }
    default: {
      const std::string flow = root.to_flow_yaml();
      const ConfigNode again = ConfigNode::load_string(flow, "flow");
      MAVSTACK_FUZZ_CHECK(again.to_flow_yaml() == flow, "flow YAML does not round-trip: '%s' -> '%s'", flow.c_str(),
                          again.to_flow_yaml().c_str());
      if ((root.is_map() || root.is_null())) ConfigNode::merged(root, root);
      int budget = 10000;
      walk(root, 0, &budget);
    }
  }
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Data (vehicles, QoS) from the source tree; no plugin folder: plugin loading runs the library's code.
  setenv("MAVSTACK_DATA_DIR", MAVSTACK_FUZZ_DEPLOY_DIR, 1);
  setenv("MAVSTACK_PLUGIN_PATH", "/nonexistent", 1);
  mavstack::runtime::builtin_registry();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return -1;
  const int kind = data[0] % kKinds;
  const std::string text(reinterpret_cast<const char*>(data) + 2, size - 2);
  const std::string name = std::string(MAVSTACK_FUZZ_DEPLOY_DIR "/") + folder(kind) + "/fuzz_input.yaml";
  try {
    load(kind, data[1], ConfigNode::load_string(text, name));
  } catch (const ConfigError&) {
  }
  return 0;
}
