#include "mavstack/common/json_writer.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

namespace mavstack::json {
std::string quote(std::string_view text) {
  std::string o = "\"";
  o.reserve(text.size() + 2);
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      o += buf;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string number(double value, const char* format) {
  if (!std::isfinite(value)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

void JsonWriter::separate([[maybe_unused]] bool key) {
  if (open_.empty()) {
    assert(text_.empty() && !key && "one value at the top level");
    return;
  }
  Level& level = open_.back();
  assert(level.object == (key || level.after_key) && "keys and values alternate in an object, arrays have no keys");
  if (level.after_key) {  // the value of the key just written
    level.after_key = false;
    return;
  }
  if (!level.empty) text_ += ',';
  if (break_pending_) {
    text_ += '\n';
    text_ += break_indent_;
    break_pending_ = false;
  } else if (!level.empty) {
    text_ += ' ';
  }
  level.empty = false;
}

JsonWriter& JsonWriter::raw(std::string_view json) {
  separate();
  text_ += json;
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  separate(true);
  text_ += quote(name);
  text_ += ": ";
  open_.back().after_key = true;
  return *this;
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  text_ += '{';
  open_.push_back(Level{true});
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  separate();
  text_ += '[';
  open_.push_back(Level{false});
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  assert(!open_.empty() && open_.back().object && !open_.back().after_key && "no object to close");
  if (break_pending_) {
    text_ += '\n';
    text_ += break_indent_;
    break_pending_ = false;
  }
  open_.pop_back();
  text_ += '}';
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  assert(!open_.empty() && !open_.back().object && "no array to close");
  if (break_pending_) {
    text_ += '\n';
    text_ += break_indent_;
    break_pending_ = false;
  }
  open_.pop_back();
  text_ += ']';
  return *this;
}

JsonWriter& JsonWriter::string(std::string_view value) { return raw(quote(value)); }

JsonWriter& JsonWriter::number(double value, const char* format) { return raw(json::number(value, format)); }

JsonWriter& JsonWriter::boolean(bool value) { return raw(value ? "true" : "false"); }

JsonWriter& JsonWriter::null() { return raw("null"); }

JsonWriter& JsonWriter::numbers(const double* values, std::size_t count, const char* format) {
  begin_array();
  for (std::size_t i = 0; i < count; ++i) number(values[i], format);
  return end_array();
}

JsonWriter& JsonWriter::strings(const std::vector<std::string>& values) {
  begin_array();
  for (const std::string& v : values) string(v);
  return end_array();
}

JsonWriter& JsonWriter::line_break(std::string_view indent) {
  break_pending_ = true;
  break_indent_ = indent;
  return *this;
}
}  // namespace mavstack::json
