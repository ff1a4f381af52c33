#include "mavstack/common/log.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

namespace mavstack::log {
namespace {
std::mutex& sink_mutex() {
  static std::mutex m;
  return m;
}
Sink& current_sink() {
  static Sink s;
  return s;
}
Level initial_level() {
  const char* env = std::getenv("MAVSTACK_LOG_LEVEL");
  if (env == nullptr) return Level::kInfo;
  if (std::strcmp(env, "debug") == 0) return Level::kDebug;
  if (std::strcmp(env, "warn") == 0) return Level::kWarn;
  if (std::strcmp(env, "error") == 0) return Level::kError;
  return Level::kInfo;
}
Level& min_level() {
  static Level l = initial_level();
  return l;
}
}  // namespace

const char* level_name(Level level) {
  switch (level) {
    case Level::kDebug: return "debug";
    case Level::kInfo: return "info";
    case Level::kWarn: return "warn";
    case Level::kError: return "error";
  }
  return "?";
}

Sink set_sink(Sink sink) {
  std::lock_guard<std::mutex> lock(sink_mutex());
  Sink previous = std::move(current_sink());
  current_sink() = std::move(sink);
  return previous;
}

void set_level(Level level) {
  std::lock_guard<std::mutex> lock(sink_mutex());
  min_level() = level;
}

void write(Level level, std::string_view origin, std::string_view text) {
  std::lock_guard<std::mutex> lock(sink_mutex());
  if (level < min_level()) return;
  if (current_sink()) {
    current_sink()(level, origin, text);
    return;
  }
  std::string line = "[";
  line += level_name(level);
  line += "] [";
  line += origin;
  line += "] ";
  line += text;
  line += '\n';
  std::fwrite(line.data(), 1, line.size(), stderr);
}

bool RateLimiter::allow(unsigned long long now_ns, unsigned long long* suppressed) {
  if (!any_ || static_cast<long long>(now_ns - last_ns_) >= period_ns_) {
    any_ = true;
    last_ns_ = now_ns;
    if (suppressed != nullptr) *suppressed = dropped_;
    dropped_ = 0;
    return true;
  }
  ++dropped_;
  return false;
}
}  // namespace mavstack::log
