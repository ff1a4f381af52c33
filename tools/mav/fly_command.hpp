#pragma once
#include <atomic>
#include <string>
#include <vector>

namespace mavstack::tools {
/// `mav fly SCENARIO.yaml [--deploy DEPLOY.yaml] [--domain N] [--record FILE.mcap] [--json]`: launches the scenario's deployment,
/// flies its phases as a ground station (a TrajectoryRequest per trajectory phase, hover phases hold), stops
/// the deployment and prints per phase the RMS and maximum 3-D error of ground truth against the reference
/// (the active trajectory sampled at each ground-truth stamp), per axis too. --record writes every topic
/// to MCAP through the Cyclone DDS recorder while the scenario flies. Exit 0 when every phase flew,
/// 1 on a rejected request, a timeout or a deployment failure, 2 on a config error.
int run_fly(const std::vector<std::string>& args, const std::atomic<bool>& stop);
}  // namespace mavstack::tools
