#pragma once
// The command line of every mav command: one parser for options and positional arguments, and the value
// parsers their options share. Errors are exceptions; each command turns them into its own usage text or
// message and exit status 2 (kExitUsage).
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mavstack::tools {
/// Exit status of every mav command on bad usage or a config error.
inline constexpr int kExitUsage = 2;

/// The command line does not fit the command (unknown option, missing value, wrong positional
/// arguments): the command prints its usage.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// `text` as a finite number (strtod, nothing after it); nullopt if it is not one.
std::optional<double> parse_number(const std::string& text);

/// The value of `option` as an integer in lo..hi. @throws std::invalid_argument "OPTION: expected LO..HI,
/// got 'TEXT'".
int parse_int_in(const std::string& option, const std::string& text, long lo, long hi);

/// A DDS domain id (--domain), 0..232. @throws std::invalid_argument "--domain: expected 0..232, got 'TEXT'".
int parse_domain(const std::string& text);

/// The comma-separated items of `text`, empty ones dropped ("a,,b" -> a, b).
std::vector<std::string> split_list(const std::string& text);

/// Comma-separated integers in lo..hi ("0,1"), at least one. @throws std::invalid_argument as
/// parse_int_in does for the first bad item (an empty one included).
std::vector<int> parse_int_list(const std::string& option, const std::string& text, long lo, long hi);

/// The options of one command. parse() walks the arguments in order: a declared option takes the next
/// `count` arguments as its values, whatever they look like ("-1" included), and runs its handler; any
/// other argument that starts with '-' (and is not "-" alone) is an unknown option; the rest are
/// positional.
class ArgParser {
 public:
  using Handler = std::function<void(const std::vector<std::string>& values)>;

  /// `name` followed by `count` values (0: a flag). `missing` words the error when they are not there
  /// ("needs 3 numbers": "--accel needs 3 numbers"); default "needs a value" / "needs N values".
  ArgParser& option(const std::string& name, int count, Handler handler, const std::string& missing = "");
  /// A flag: *set becomes true.
  ArgParser& flag(const std::string& name, bool* set);
  /// An option with one value: *value is the last one given.
  ArgParser& value(const std::string& name, std::string* value);
  /// An option with one value that may repeat: every value, in order.
  ArgParser& values(const std::string& name, std::vector<std::string>* values);

  /// The positional arguments, in order. @throws UsageError "unknown option '--x'" or "--x needs a
  /// value"; what a handler throws (UsageError, std::invalid_argument) passes through.
  std::vector<std::string> parse(const std::vector<std::string>& args) const;

 private:
  struct Option {
    std::string name;
    int count;
    Handler handler;
    std::string missing;
  };
  const Option* find(const std::string& name) const;

  std::vector<Option> options_;
};
}  // namespace mavstack::tools
