#pragma once
// JSON text, written in order: every --json output of `mav` and the flight report's report.json. Strings
// are always escaped; numbers take the printf format their output documents; the layout (where lines
// break) is the caller's, so that existing outputs keep their exact text.
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace mavstack::json {
/// `text` as a JSON string: quotes and backslashes escaped, control characters (< 0x20) as \u00xx; other
/// bytes (UTF-8) as they are.
std::string quote(std::string_view text);

/// `value` printed with `format` (one printf conversion of a double), or null if it is not finite.
std::string number(double value, const char* format = "%.17g");

/// Writes one JSON value: objects and arrays opened and closed explicitly, elements separated by ", " and
/// keys followed by ": ". After line_break(indent) the next separator or closing bracket starts a new line
/// with that indent instead. Misuse (a key outside an object, a value without its key, closing what is not
/// open) is a bug: assertions.
class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);

  JsonWriter& string(std::string_view value);
  /// See number(): null if not finite.
  JsonWriter& number(double value, const char* format = "%.17g");
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  JsonWriter& integer(T value) {
    return raw(std::to_string(value));
  }
  JsonWriter& boolean(bool value);
  JsonWriter& null();
  /// An array of `count` numbers, each as number() prints it.
  JsonWriter& numbers(const double* values, std::size_t count, const char* format = "%.17g");
  /// An array of strings.
  JsonWriter& strings(const std::vector<std::string>& values);

  /// The next separator (or closing bracket) is followed by a newline and `indent`.
  JsonWriter& line_break(std::string_view indent = "");

  /// The text so far; complete once every object and array is closed.
  const std::string& text() const { return text_; }

 private:
  // A value of any kind, already JSON text: separator (or nothing after a key), then the text.
  JsonWriter& raw(std::string_view json);
  // What goes before the next key (key) or value: ",", then " " or the pending line break; nothing
  // before a key's value or an object's or array's first element (bar the line break).
  void separate(bool key = false);

  struct Level {
    bool object;
    bool empty{true};
    bool after_key{false};
  };
  std::string text_;
  std::vector<Level> open_;
  bool break_pending_{false};
  std::string break_indent_;
};
}  // namespace mavstack::json
