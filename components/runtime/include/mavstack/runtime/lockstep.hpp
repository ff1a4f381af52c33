#pragma once
// The clock a process runs on, and the lockstep protocol in one place.
//
// Lockstep: the plant publishes step k's samples, the IMU sample last, and integrates step k only once the
// rotor command answering that IMU sample's stamp has come back. The IMU sample is the request: it carries
// an attempt number and a call (msg::LOCKSTEP_*). A late answer is asked for again by sending the same
// sample again, so a lost best-effort sample is never skipped:
//   attempts 0..retries        kRequest: answer from this step's inputs
//   then, every timeout_s      kFinal:   a component whose input has no live (matched) writer answers with
//                                        its fallback (e.g. the rate loop without an outer loop)
//   after fallback_after_s     kLast:    every component answers with what it has (an input alive but silent)
//   after give_up_s            the plant steps on with the last command, a counted lockstep timeout: only
//                              when a component of the loop itself is gone
// Every component on the loop answers a stamp once and repeats that same answer when asked again
// (step_responder.hpp), so a re-sent step changes nothing: the flight does not depend on load or deployment.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mavstack::config {
class ConfigNode;
}

namespace mavstack::runtime {
enum class ClockMode {
  kLockstep,  // simulated time advances when the stack has answered each step (deterministic)
  kRealtime,  // time comes from a wall-clock source (the real-time plant, a vehicle's sensors)
};

struct LockstepSettings {
  double timeout_s{0.05};        // wall time the plant waits for an answer before sending the step again
  int retries{1};                // re-sends as plain requests before the final calls
  double fallback_after_s{1.0};  // final calls for this long (wall s), then last calls
  double give_up_s{5.0};         // no answer for this long after the first send (wall s): step on, a timeout
};

struct ClockSettings {
  ClockMode mode{ClockMode::kLockstep};
  LockstepSettings lockstep;
};

const char* to_string(ClockMode mode);
/// "lockstep" or "realtime". @throws std::invalid_argument naming the accepted values.
ClockMode parse_clock_mode(const std::string& text);

/// Lays the optional keys `clock` (lockstep | realtime) and `lockstep` (a map of LockstepSettings' keys) of
/// `node` (a process file's `process:`, a deployment's `deployment:`, a scenario's `scenario:`) over
/// `settings`. Returns whether either key was given. @throws config::ConfigError naming file, line and key.
bool read_clock_settings(const config::ConfigNode& node, ClockSettings* settings);
/// Lays a `lockstep` map (as `mav run --lockstep '{retries: 0}'` takes it) over `settings`.
void read_lockstep_settings(const config::ConfigNode& map, LockstepSettings* settings);
/// The command line's `--clock MODE` (empty: unchanged) and `--lockstep '{KEY: VALUE, ...}'` maps, in order,
/// laid over `settings`. @throws std::invalid_argument (a bad mode), config::ConfigError (a bad map).
void apply_clock_options(const std::string& clock, const std::vector<std::string>& lockstep, ClockSettings* settings);
/// The settings as one flow map, as read_lockstep_settings takes it back.
std::string lockstep_flow_yaml(const LockstepSettings& settings);

/// What a lockstep request asks for (msg::ImuSample::lockstep_call).
enum class LockstepCall : std::uint8_t { kRequest = 0, kFinal = 1, kLast = 2 };

/// The plant's side, without DDS or clocks: which call to send for a step unanswered `waited_s` after its
/// first send, or nullopt to give up (step on with the last command).
struct LockstepAttempt {
  std::uint16_t attempt;
  LockstepCall call;
};
class LockstepRequester {
 public:
  explicit LockstepRequester(const LockstepSettings& settings) : settings_(settings) {}
  /// The next re-send after `resends` re-sends so far, sent once `waited_s` of wall time passed since the
  /// step's first send; nullopt: give up.
  std::optional<LockstepAttempt> next(int resends, double waited_s) const;
  const LockstepSettings& settings() const { return settings_; }

 private:
  LockstepSettings settings_;
};

/// A component's side: whether to answer a step now with its fallback rather than wait for a missing
/// input. `inputs_alive`: every input it waits for has a matched writer.
constexpr bool answer_with_fallback(LockstepCall call, bool inputs_alive) {
  return call == LockstepCall::kLast || (call == LockstepCall::kFinal && !inputs_alive);
}

}  // namespace mavstack::runtime
