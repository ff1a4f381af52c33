// The lockstep protocol without DDS: which call the plant sends when, what a component answers, and the
// settings as files and command lines give them.
#include <gtest/gtest.h>

#include "mavstack/config/config_node.hpp"
#include "mavstack/runtime/lockstep.hpp"

namespace mavstack::runtime {
namespace {
config::ConfigNode yaml(const std::string& text) { return config::ConfigNode::load_string(text, "test.yaml"); }

TEST(LockstepRequester, RequestsThenFinalCallsThenLastCallsThenGivesUp) {
  LockstepSettings s;
  s.timeout_s = 0.05;
  s.retries = 2;
  s.fallback_after_s = 1.0;
  s.give_up_s = 5.0;
  const LockstepRequester r(s);
  // Re-sends 1 and 2 ask again plainly, whatever the wall time says (a slow machine only slows them).
  for (int resends : {0, 1}) {
    const auto a = r.next(resends, 0.05 * (resends + 1));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->attempt, resends + 1);
    EXPECT_EQ(a->call, LockstepCall::kRequest);
  }
  // Then final calls until fallback_after_s after the first of them ((retries + 1) * timeout_s = 0.15 s).
  EXPECT_EQ(r.next(2, 0.15)->call, LockstepCall::kFinal);
  EXPECT_EQ(r.next(2, 0.15)->attempt, 3);
  EXPECT_EQ(r.next(20, 1.149)->call, LockstepCall::kFinal);
  EXPECT_EQ(r.next(21, 1.15)->call, LockstepCall::kLast);
  EXPECT_EQ(r.next(90, 4.999)->call, LockstepCall::kLast);
  EXPECT_FALSE(r.next(91, 5.0));
}

TEST(LockstepRequester, RetriesZeroGoesStraightToTheFinalCall) {
  LockstepSettings s;
  s.retries = 0;
  const auto a = LockstepRequester(s).next(0, s.timeout_s);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->attempt, 1);
  EXPECT_EQ(a->call, LockstepCall::kFinal);
}

TEST(LockstepRequester, GiveUpZeroAsksForEver) {
  LockstepSettings s;
  s.give_up_s = 0.0;
  const auto a = LockstepRequester(s).next(100000, 1e6);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->call, LockstepCall::kLast);
  EXPECT_EQ(a->attempt, 65535);  // saturates, never wraps to a first send
}

TEST(Lockstep, FallbackOnlyWhenThePlantSaysSo) {
  EXPECT_FALSE(answer_with_fallback(LockstepCall::kRequest, false));
  EXPECT_FALSE(answer_with_fallback(LockstepCall::kRequest, true));
  EXPECT_TRUE(answer_with_fallback(LockstepCall::kFinal, false));
  EXPECT_FALSE(answer_with_fallback(LockstepCall::kFinal, true));
  EXPECT_TRUE(answer_with_fallback(LockstepCall::kLast, true));
  EXPECT_TRUE(answer_with_fallback(LockstepCall::kLast, false));
}

TEST(ClockSettings, ReadFromAFileAndLaidOverInOrder) {
  ClockSettings c;
  EXPECT_FALSE(read_clock_settings(yaml("{name: p}"), &c));
  EXPECT_EQ(c.mode, ClockMode::kLockstep);
  EXPECT_TRUE(read_clock_settings(yaml("{clock: realtime, lockstep: {retries: 3}}"), &c));
  EXPECT_EQ(c.mode, ClockMode::kRealtime);
  EXPECT_EQ(c.lockstep.retries, 3);
  EXPECT_DOUBLE_EQ(c.lockstep.timeout_s, 0.05);  // untouched keys keep their value
  apply_clock_options("lockstep", {"{timeout_s: 0.01}"}, &c);
  EXPECT_EQ(c.mode, ClockMode::kLockstep);
  EXPECT_DOUBLE_EQ(c.lockstep.timeout_s, 0.01);
  EXPECT_EQ(c.lockstep.retries, 3);
  // The flow map a launcher passes on reads back to the same settings.
  ClockSettings back;
  apply_clock_options("", {lockstep_flow_yaml(c.lockstep)}, &back);
  EXPECT_EQ(back.lockstep.retries, c.lockstep.retries);
  EXPECT_EQ(back.lockstep.timeout_s, c.lockstep.timeout_s);
  EXPECT_EQ(back.lockstep.fallback_after_s, c.lockstep.fallback_after_s);
  EXPECT_EQ(back.lockstep.give_up_s, c.lockstep.give_up_s);
}

TEST(ClockSettings, ErrorsNameTheKeyAndTheRange) {
  const auto message = [](const std::string& text) {
    try {
      ClockSettings c;
      read_clock_settings(yaml(text), &c);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{clock: wall}").find("clock: expected lockstep or realtime, got 'wall'"), std::string::npos);
  EXPECT_NE(message("{lockstep: {retries: -1}}").find("retries: must be in 0..100"), std::string::npos);
  EXPECT_NE(message("{lockstep: {timeout_s: 0}}").find("timeout_s: must be in (0, 10] s"), std::string::npos);
  EXPECT_NE(message("{lockstep: {give_up_s: 0.1}}").find("give_up_s: must be 0 (never) or more than"),
            std::string::npos);
  EXPECT_NE(message("{lockstep: {retry: 1}}").find("unknown key 'retry'"), std::string::npos);
  ClockSettings c;
  EXPECT_THROW(apply_clock_options("fast", {}, &c), std::invalid_argument);
}
}  // namespace
}  // namespace mavstack::runtime
