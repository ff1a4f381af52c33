#pragma once
// Minimal logging: one line per message on stderr, "[level] [component] text". The sink is replaceable
// so that tests can assert on what a failure reports.
#include <functional>
#include <string>
#include <string_view>

namespace mavstack::log {
enum class Level { kDebug, kInfo, kWarn, kError };

using Sink = std::function<void(Level, std::string_view origin, std::string_view text)>;

/// Replaces the sink (nullptr restores stderr); returns the previous one. Thread-safe.
Sink set_sink(Sink sink);
/// Messages below this level are dropped (default kInfo; MAVSTACK_LOG_LEVEL=debug|info|warn|error).
void set_level(Level level);

void write(Level level, std::string_view origin, std::string_view text);
inline void debug(std::string_view origin, std::string_view text) { write(Level::kDebug, origin, text); }
inline void info(std::string_view origin, std::string_view text) { write(Level::kInfo, origin, text); }
inline void warn(std::string_view origin, std::string_view text) { write(Level::kWarn, origin, text); }
inline void error(std::string_view origin, std::string_view text) { write(Level::kError, origin, text); }

const char* level_name(Level level);

/// Lets through at most one message per `period_s` of the caller's clock (stamps, not wall time); counts
/// the rest so the next message can say how many were suppressed.
class RateLimiter {
 public:
  explicit RateLimiter(double period_s) : period_ns_(static_cast<long long>(period_s * 1e9)) {}
  /// True if a message at `now_ns` may be written; *suppressed gets the count dropped since the last one.
  bool allow(unsigned long long now_ns, unsigned long long* suppressed);

 private:
  long long period_ns_;
  bool any_{false};
  unsigned long long last_ns_{0};
  unsigned long long dropped_{0};
};
}  // namespace mavstack::log
