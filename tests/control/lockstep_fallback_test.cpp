// Lockstep without an outer loop: the plant's final call for each step makes the rate loop answer with its
// fallback (levelling, hover thrust), whatever the number of retries; the plant never steps without an
// answer, and no step needs a last call or a timeout. The stack runs composed on a thread of the test.
#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <string>

#include "dds_test_util.hpp"
#include "hosted_process.hpp"
#include "mavstack/common/paths.hpp"
#include "mavstack/dds/endpoint.hpp"
#include "mavstack/msg/control.h"
#include "mavstack/rate_control/rate_controller_config.hpp"

namespace mavstack {
namespace {
const std::string kDeploy = paths::data_dir();

std::uint64_t counter(const runtime::ProcessResult& r, const std::string& component, const std::string& name) {
  for (const auto& c : r.components) {
    if (c.name != component) continue;
    for (const auto& [k, v] : c.health.counters) {
      if (k == name) return v;
    }
  }
  ADD_FAILURE() << "no counter " << component << "." << name;
  return 0;
}

class LockstepFallback : public ::testing::TestWithParam<int> {};

TEST_P(LockstepFallback, ASilentOuterLoopIsAnsweredWithTheFallbackAtTheFinalCall) {
  const int retries = GetParam();
  const int domain = 160 + retries;
  constexpr std::uint64_t kSteps = 100;
  const double fallback_thrust =
      rate_control::load_rate_controller_config(config::ConfigNode::load_file(kDeploy + "/control/rate_control.yaml"))
          .fallback_thrust;

  dds::Participant p = test::make_participant(domain, "listener");
  std::mutex m;
  std::map<std::uint64_t, msg::AngularAccelThrust> outputs;  // by stamp
  std::uint64_t duplicates = 0;
  dds::Reader<msg::AngularAccelThrust> reader(p, "angular_accel_thrust",
                                              [&](const msg::AngularAccelThrust& u, const dds::SampleInfo&) {
                                                std::lock_guard<std::mutex> lock(m);
                                                duplicates += !outputs.emplace(u.header().stamp_ns(), u).second;
                                              });
  const std::string yaml =
      "process: {name: no_outer_loop, domain_id: " + std::to_string(domain) +
      ", clock: lockstep, lockstep: {timeout_s: 0.005, retries: " + std::to_string(retries) +
      ", fallback_after_s: 2.0, give_up_s: 10}}\n"
      "components:\n"
      "  - {name: plant, type: plant, config: {vehicle: " + kDeploy + "/vehicles/firefly.yaml, sim_file: " + kDeploy +
      "/sim/default.yaml, wait_for_readers: 2, wait_for_pose_readers: 1}}\n"
      "  - {name: estimator, type: estimator, config_file: " + kDeploy + "/estimation/ekf.yaml}\n"
      "  - {name: rate_controller, type: rate_controller, config: {controller_file: " + kDeploy +
      "/control/rate_control.yaml}}\n"
      "  - {name: allocator, type: allocator, config: {vehicle: " + kDeploy + "/vehicles/firefly.yaml}}\n";
  test::HostedProcess stack(yaml);
  ASSERT_TRUE(test::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return outputs.size() >= kSteps;
      },
      60.0));
  const runtime::ProcessResult& result = stack.stop();

  const std::uint64_t steps = counter(result, "plant", "steps");
  EXPECT_GE(steps, kSteps - 1);
  EXPECT_EQ(counter(result, "plant", "lockstep_timeouts"), 0u);
  EXPECT_EQ(counter(result, "plant", "lockstep_last_calls"), 0u);
  // Every step: the request, `retries` re-sent requests, then the final call that the fallback answers (the
  // step in progress when the test stopped the stack may have had its final call too).
  const std::uint64_t finals = counter(result, "plant", "lockstep_final_calls");
  EXPECT_GE(finals, steps);
  EXPECT_LE(finals, steps + 1);
  const std::uint64_t resends = counter(result, "plant", "lockstep_resends");
  EXPECT_GE(resends, (retries + 1) * steps);
  EXPECT_LE(resends, (retries + 1) * (steps + 1));
  EXPECT_EQ(counter(result, "rate_controller", "fallbacks"), counter(result, "rate_controller", "updates"));

  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(duplicates, 0u);  // answered once per step
  // From the first this reader got (its match with the stack's writer may come a few steps late).
  std::uint64_t expected_stamp = outputs.begin()->first;
  for (const auto& [stamp, u] : outputs) {
    EXPECT_EQ(stamp, expected_stamp) << "a step without an answer";
    expected_stamp = stamp + 1000000;
    EXPECT_TRUE(u.status_flags() & msg::CONTROL_FALLBACK) << stamp;
    EXPECT_DOUBLE_EQ(u.thrust_m_s2(), fallback_thrust) << stamp;
  }
}

INSTANTIATE_TEST_SUITE_P(Retries, LockstepFallback, ::testing::Values(0, 1, 2, 3));
}  // namespace
}  // namespace mavstack
