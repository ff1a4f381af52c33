#include "mavstack/rate_control/rate_controller_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mavstack/config/config_node.hpp"

namespace mavstack::rate_control {
namespace {
struct Problem {
  const char* key{nullptr};  // null: no problem
  const char* reason{nullptr};
};

// The one list of checks, shared by the loader (ConfigError at the key) and validate().
Problem first_problem(const RateControllerConfig& c) {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!(c.k_w.allFinite() && (c.k_w.array() > 0.0).all())) return {"k_w", "gains must be > 0"};
  if (!pos(c.command_timeout_s)) return {"command_timeout_s", "must be > 0"};
  if (!pos(c.fallback_thrust)) return {"fallback_thrust", "must be > 0"};
  if (!(std::isfinite(c.fallback_level_gain) && c.fallback_level_gain >= 0.0)) {
    return {"fallback_level_gain", "must be >= 0"};
  }
  if (!pos(c.fallback_max_rate)) return {"fallback_max_rate", "must be > 0"};
  return {};
}
}  // namespace

void validate(const RateControllerConfig& config) {
  const Problem p = first_problem(config);
  if (p.key != nullptr) throw std::invalid_argument(std::string(p.key) + ": " + p.reason);
}

RateControllerConfig load_rate_controller_config(const config::ConfigNode& node) {
  RateControllerConfig c;
  node.reject_unknown_keys(
      {"k_w", "command_timeout_s", "fallback_thrust", "fallback_level_gain", "fallback_max_rate"});
  node.read_optional("k_w", &c.k_w);
  node.read_optional("command_timeout_s", &c.command_timeout_s);
  node.read_optional("fallback_thrust", &c.fallback_thrust);
  node.read_optional("fallback_level_gain", &c.fallback_level_gain);
  node.read_optional("fallback_max_rate", &c.fallback_max_rate);
  const Problem p = first_problem(c);
  if (p.key != nullptr) node.check(false, p.key, p.reason);
  return c;
}

}  // namespace mavstack::rate_control
