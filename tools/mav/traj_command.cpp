#include "traj_command.hpp"

#include <cstdio>
#include <string>

#include "mavstack/common/json_writer.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/trajectory/time_allocation.hpp"
#include "mavstack/trajectory/trajectory_request.hpp"
#include "mavstack/trajectory/trajectory_request_config.hpp"
#include "cli_args.hpp"

namespace mavstack::tools {
namespace {
constexpr int kExitBadRequest = 2;
constexpr const char* kAxisNames[4] = {"x", "y", "z", "yaw"};

int traj_usage() {
  std::fprintf(stderr, "usage: mav traj plan REQUEST.yaml [--json]\n");
  return kExitBadRequest;
}

void print_json(const trajectory::PlannedTrajectory& plan) {
  // %.17g round-trips every double: the output is used to check optimality independently.
  constexpr const char* kNumber = "%.17g";
  json::JsonWriter w;
  w.begin_object().key("optimize").string(trajectory::objective_name(plan.optimize)).key("degree").integer(plan.degree);
  w.key("segments").begin_array();
  for (const trajectory::Segment& segment : plan.trajectory.segments()) {
    w.begin_object().key("duration").number(segment.duration_s, kNumber).key("coefficients").begin_object();
    for (int axis = 0; axis < 4; ++axis) {
      w.key(kAxisNames[axis]).begin_array();
      for (Eigen::Index k = 0; k < segment.coefficients.cols(); ++k) w.number(segment.coefficients(axis, k), kNumber);
      w.end_array();
    }
    w.end_object().end_object();
  }
  w.end_array().key("cost").number(plan.cost, kNumber).end_object();
  std::printf("%s\n", w.text().c_str());
}

void print_summary(const trajectory::PlannedTrajectory& plan) {
  const auto& segs = plan.trajectory.segments();
  std::printf("optimize %s, degree %d, %zu segments, total time %.3f s, cost %.6g\n",
              std::string(trajectory::objective_name(plan.optimize)).c_str(), plan.degree, segs.size(),
              plan.trajectory.duration(), plan.cost);
  if (plan.allocation.solves > 0) {
    std::printf("time allocation: %d iterations, %d solves, every segment within %.2f %% of its tightest limit: %s\n",
                plan.allocation.iterations, plan.allocation.solves, 100.0 * (1.0 - plan.allocation.min_tightness),
                plan.allocation.converged ? "yes" : "no (best feasible iterate)");
  }
  std::printf("peaks are the largest per-axis |x|, |y|, |z| derivative on the segment\n");
  std::printf("%4s %10s %12s %14s %14s\n", "seg", "T (s)", "v (m/s)", "a (m/s^2)", "j (m/s^3)");
  const auto peaks = trajectory::segment_peaks(plan.trajectory);
  for (std::size_t m = 0; m < segs.size(); ++m) {
    std::printf("%4zu %10.4f %12.4f %14.4f %14.4f\n", m, segs[m].duration_s, peaks[m][0], peaks[m][1], peaks[m][2]);
  }
}
}  // namespace

int run_traj(const std::vector<std::string>& args) {
  bool json = false;
  std::vector<std::string> positional;
  try {
    positional = ArgParser().flag("--json", &json).parse(args);
  } catch (const UsageError&) {
    return traj_usage();
  }
  if (positional.size() != 2 || positional[0] != "plan") return traj_usage();
  const std::string& file = positional[1];
  try {
    const config::ConfigNode root = config::ConfigNode::load_file(file);
    const trajectory::TrajectoryRequest request = trajectory::load_trajectory_request(root);
    // Offline: no geofence and no segment cap beyond the planner's own (the service config sets those).
    trajectory::TrajectoryServiceConfig options;
    options.max_segments = 1000000;
    const trajectory::PlanOutcome outcome = trajectory::plan_trajectory(request, options);
    if (outcome.rejection) throw trajectory::to_config_error(root, *outcome.rejection);
    if (json) {
      print_json(*outcome.plan);
    } else {
      print_summary(*outcome.plan);
    }
    return 0;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadRequest;
  }
}
}  // namespace mavstack::tools
