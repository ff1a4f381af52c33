#include "cli_args.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mavstack::tools {
std::optional<double> parse_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

int parse_int_in(const std::string& option, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  const long x = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || x < lo || x > hi) {
    throw std::invalid_argument(option + ": expected " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" +
                                text + "'");
  }
  return static_cast<int>(x);
}

int parse_domain(const std::string& text) { return parse_int_in("--domain", text, 0, 232); }

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

std::vector<int> parse_int_list(const std::string& option, const std::string& text, long lo, long hi) {
  std::vector<int> values;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    values.push_back(parse_int_in(option, text.substr(start, comma - start), lo, hi));
    start = comma + 1;
  }
  return values;
}

ArgParser& ArgParser::option(const std::string& name, int count, Handler handler, const std::string& missing) {
  options_.push_back(Option{name, count, std::move(handler), missing});
  return *this;
}

ArgParser& ArgParser::flag(const std::string& name, bool* set) {
  return option(name, 0, [set](const std::vector<std::string>&) { *set = true; });
}

ArgParser& ArgParser::value(const std::string& name, std::string* value) {
  return option(name, 1, [value](const std::vector<std::string>& v) { *value = v[0]; });
}

ArgParser& ArgParser::values(const std::string& name, std::vector<std::string>* values) {
  return option(name, 1, [values](const std::vector<std::string>& v) { values->push_back(v[0]); });
}

const ArgParser::Option* ArgParser::find(const std::string& name) const {
  for (const Option& o : options_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

std::vector<std::string> ArgParser::parse(const std::vector<std::string>& args) const {
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const Option* o = find(a);
    if (o == nullptr) {
      if (a.size() > 1 && a[0] == '-') throw UsageError("unknown option '" + a + "'");
      positional.push_back(a);
      continue;
    }
    const auto count = static_cast<std::size_t>(o->count);
    if (args.size() - i - 1 < count) {
      throw UsageError(a + " " +
                       (!o->missing.empty() ? o->missing
                        : count == 1        ? std::string("needs a value")
                                            : "needs " + std::to_string(count) + " values"));
    }
    o->handler(std::vector<std::string>(args.begin() + static_cast<long>(i) + 1,
                                        args.begin() + static_cast<long>(i + 1 + count)));
    i += count;
  }
  return positional;
}
}  // namespace mavstack::tools
