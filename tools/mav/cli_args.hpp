#pragma once
// Command-line values shared by the mav commands.
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace mavstack::tools {
/// The value of `option` as an integer in lo..hi. @throws std::invalid_argument naming the option.
inline int parse_int_in(const std::string& option, const std::string& v, long lo, long hi) {
  char* end = nullptr;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || x < lo || x > hi) {
    throw std::invalid_argument(option + ": expected " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" +
                                v + "'");
  }
  return static_cast<int>(x);
}
}  // namespace mavstack::tools
