#include "mavstack/runtime/lockstep.hpp"

#include <cstdio>
#include <stdexcept>

#include "mavstack/config/config_node.hpp"

namespace mavstack::runtime {
const char* to_string(ClockMode mode) { return mode == ClockMode::kLockstep ? "lockstep" : "realtime"; }

ClockMode parse_clock_mode(const std::string& text) {
  if (text == "lockstep") return ClockMode::kLockstep;
  if (text == "realtime") return ClockMode::kRealtime;
  throw std::invalid_argument("expected lockstep or realtime, got '" + text + "'");
}

void read_lockstep_settings(const config::ConfigNode& map, LockstepSettings* s) {
  if (!map.is_map()) map.fail("expected a map of timeout_s, retries, fallback_after_s, give_up_s");
  map.reject_unknown_keys({"timeout_s", "retries", "fallback_after_s", "give_up_s"});
  map.read_optional("timeout_s", &s->timeout_s);
  map.read_optional("retries", &s->retries);
  map.read_optional("fallback_after_s", &s->fallback_after_s);
  map.read_optional("give_up_s", &s->give_up_s);
  map.check(s->timeout_s > 0.0 && s->timeout_s <= 10.0, "timeout_s", "must be in (0, 10] s");
  map.check(s->retries >= 0 && s->retries <= 100, "retries", "must be in 0..100");
  map.check(s->fallback_after_s >= 0.0 && s->fallback_after_s <= 60.0, "fallback_after_s", "must be in [0, 60] s");
  const double last_call_s = (s->retries + 1) * s->timeout_s + s->fallback_after_s;
  map.check(s->give_up_s == 0.0 || s->give_up_s > last_call_s, "give_up_s",
            "must be 0 (never) or more than (retries + 1) * timeout_s + fallback_after_s = " +
                std::to_string(last_call_s) + " s, when the last calls start");
}

bool read_clock_settings(const config::ConfigNode& node, ClockSettings* settings) {
  bool found = false;
  std::string mode;
  if (node.read_optional("clock", &mode)) {
    found = true;
    try {
      settings->mode = parse_clock_mode(mode);
    } catch (const std::invalid_argument& e) {
      node.child("clock").fail(e.what());
    }
  }
  if (node.has("lockstep")) {
    found = true;
    read_lockstep_settings(node.child("lockstep"), &settings->lockstep);
  }
  return found;
}

void apply_clock_options(const std::string& clock, const std::vector<std::string>& lockstep, ClockSettings* settings) {
  if (!clock.empty()) {
    try {
      settings->mode = parse_clock_mode(clock);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--clock: ") + e.what());
    }
  }
  for (const std::string& map : lockstep) {
    read_lockstep_settings(config::ConfigNode::load_string(map, "--lockstep"), &settings->lockstep);
  }
}

std::string lockstep_flow_yaml(const LockstepSettings& s) {
  char text[160];
  std::snprintf(text, sizeof text, "{timeout_s: %.17g, retries: %d, fallback_after_s: %.17g, give_up_s: %.17g}",
                s.timeout_s, s.retries, s.fallback_after_s, s.give_up_s);
  return text;
}

std::optional<LockstepAttempt> LockstepRequester::next(int resends, double waited_s) const {
  if (settings_.give_up_s > 0.0 && waited_s >= settings_.give_up_s) return std::nullopt;
  const auto attempt = static_cast<std::uint16_t>(resends + 1 < 65535 ? resends + 1 : 65535);
  if (resends < settings_.retries) return LockstepAttempt{attempt, LockstepCall::kRequest};
  const double last_call_s = (settings_.retries + 1) * settings_.timeout_s + settings_.fallback_after_s;
  return LockstepAttempt{attempt, waited_s < last_call_s ? LockstepCall::kFinal : LockstepCall::kLast};
}
}  // namespace mavstack::runtime
