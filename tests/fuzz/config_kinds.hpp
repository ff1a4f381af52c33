#pragma once
// The file kinds of fuzz_config (its input's byte 0), shared with fuzz_seeds.
namespace mavstack::fuzz {
enum Kind {
  kVehicle,
  kProcess,
  kDeployment,
  kScenario,
  kTrajectoryRequest,
  kTrajectoryService,
  kSim,
  kRateController,
  kPositionController,
  kEstimator,
  kSysidOptions,
  kExcitation,
  kComponentConfig,  // byte 1 picks the component type of the builtin registry
  kGeneric,
  kKinds
};

// The folder (under deploy/) a file of this kind lives in.
inline const char* folder(int kind) {
  switch (kind) {
    case kVehicle: return "vehicles";
    case kProcess: return "processes/stack";
    case kDeployment: return "deployments";
    case kScenario: return "scenarios";
    case kTrajectoryRequest: case kTrajectoryService: return "trajectories";
    case kSim: return "sim";
    case kRateController: case kPositionController: return "control";
    case kEstimator: return "estimation";
    case kSysidOptions: case kExcitation: return "sysid";
    default: return "processes";
  }
}

}  // namespace mavstack::fuzz
