#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "mavstack/common/json_writer.hpp"

namespace mavstack::json {
namespace {
// Quotes and backslashes get a backslash, control characters \u00xx (RFC 8259 7), UTF-8 stays as it is.
TEST(JsonQuote, EscapesQuoteBackslashAndControlCharacters) {
  EXPECT_EQ(quote("plain"), "\"plain\"");
  EXPECT_EQ(quote("say \"hi\""), "\"say \\\"hi\\\"\"");
  EXPECT_EQ(quote("C:\\dir"), "\"C:\\\\dir\"");
  EXPECT_EQ(quote("a\nb\tc\x01"), "\"a\\u000ab\\u0009c\\u0001\"");
  EXPECT_EQ(quote(std::string("nul\0x", 5)), "\"nul\\u0000x\"");
  EXPECT_EQ(quote("\xc3\xa9t\xc3\xa9"), "\"\xc3\xa9t\xc3\xa9\"");
}

// Numbers take the caller's format; a non-finite one is null (JSON has no NaN).
TEST(JsonNumber, FormatAndNonFiniteAsNull) {
  EXPECT_EQ(number(0.1), "0.10000000000000001");
  EXPECT_EQ(number(0.1, "%.9g"), "0.1");
  EXPECT_EQ(number(2.5, "%.3f"), "2.500");
  EXPECT_EQ(number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(number(-std::numeric_limits<double>::infinity(), "%g"), "null");
}

// Elements are separated by ", ", keys followed by ": ", nested values and empty containers included.
TEST(JsonWriter, CompactLayout) {
  JsonWriter w;
  const double xyz[] = {1.0, 0.5, -2.0};
  w.begin_object().key("name").string("a\"b").key("ok").boolean(true).key("n").integer(42);
  w.key("v").numbers(xyz, 3, "%g").key("none").null().key("empty").begin_array().end_array();
  w.key("o").begin_object().key("k").strings({"x", "y"}).end_object().end_object();
  EXPECT_EQ(w.text(), "{\"name\": \"a\\\"b\", \"ok\": true, \"n\": 42, \"v\": [1, 0.5, -2], \"none\": null, "
                      "\"empty\": [], \"o\": {\"k\": [\"x\", \"y\"]}}");
}

// A line break replaces the space after the next comma (or comes before the first element or the
// closing bracket): the multi-line layouts of `mav topics --json` and report.json.
TEST(JsonWriter, LineBreaksBeforeElementsAndClosingBracket) {
  JsonWriter w;
  w.begin_array();
  for (int i = 0; i < 2; ++i) w.line_break("  ").begin_object().key("i").integer(i).end_object();
  w.line_break().end_array();
  EXPECT_EQ(w.text(), "[\n  {\"i\": 0},\n  {\"i\": 1}\n]");

  JsonWriter o;
  o.begin_object().key("a").integer(1).line_break("  ").key("b").begin_array().integer(2);
  o.line_break("    ").integer(3).end_array().end_object();
  EXPECT_EQ(o.text(), "{\"a\": 1,\n  \"b\": [2,\n    3]}");
}
}  // namespace
}  // namespace mavstack::json
