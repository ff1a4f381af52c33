// The argument parser and value parsers of every mav command.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_args.hpp"

namespace mavstack::tools {
namespace {
using Args = std::vector<std::string>;

// Options take their values wherever they stand, flags none; the rest is positional, in order.
TEST(ArgParser, OptionsAnywherePositionalsInOrder) {
  std::string domain;
  bool json = false;
  std::vector<std::string> sets;
  const Args positional = ArgParser()
                              .value("--domain", &domain)
                              .flag("--json", &json)
                              .values("--set", &sets)
                              .parse({"a.yaml", "--set", "x=1", "--domain", "7", "b", "--json", "--set", "y=2"});
  EXPECT_EQ(positional, (Args{"a.yaml", "b"}));
  EXPECT_EQ(domain, "7");
  EXPECT_TRUE(json);
  EXPECT_EQ(sets, (Args{"x=1", "y=2"}));
}

// A value is taken as it is, even when it looks like an option or a negative number.
TEST(ArgParser, ValuesMayStartWithADash) {
  std::string rate;
  std::vector<std::string> accel;
  ArgParser()
      .value("--rate", &rate)
      .option("--accel", 3, [&](const Args& v) { accel = v; })
      .parse({"--rate", "-1", "--accel", "-1", "--rate", "2.5"});
  EXPECT_EQ(rate, "-1");  // the second --rate is one of --accel's values
  EXPECT_EQ(accel, (Args{"-1", "--rate", "2.5"}));
  ArgParser().value("--rate", &rate).parse({"--rate", "1", "--rate", "3"});
  EXPECT_EQ(rate, "3");  // the last one given
}

// Unknown options and missing values are usage errors that name the option; "-" alone is positional.
TEST(ArgParser, UnknownOptionAndMissingValueAreUsageErrors) {
  std::string v;
  try {
    ArgParser().value("--out", &v).parse({"f", "--bogus"});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "unknown option '--bogus'");
  }
  try {
    ArgParser().value("--out", &v).parse({"f", "--out"});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--out needs a value");
  }
  try {
    ArgParser().option("--accel", 3, [](const Args&) {}, "needs 3 numbers").parse({"--accel", "1", "2"});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--accel needs 3 numbers");
  }
  EXPECT_EQ(ArgParser().parse({"-"}), Args{"-"});
}

// A handler's error passes through, so a command reports a bad value in its own words.
TEST(ArgParser, HandlerErrorsPassThrough) {
  ArgParser p;
  p.option("--domain", 1, [](const Args& v) { parse_domain(v[0]); });
  try {
    p.parse({"--domain", "300"});
    FAIL();
  } catch (const UsageError&) {
    FAIL() << "a bad value is not a usage error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--domain: expected 0..232, got '300'");
  }
}

// Numbers: finite and nothing after them.
TEST(ParseNumber, FiniteWithoutTrailingText) {
  EXPECT_EQ(parse_number("2.5"), 2.5);
  EXPECT_EQ(parse_number("-1e3"), -1000.0);
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("1x"));
  EXPECT_FALSE(parse_number("fast"));
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("nan"));
}

// Integers in a range, the message naming the option, the range and the text.
TEST(ParseIntIn, RangeAndMessage) {
  EXPECT_EQ(parse_int_in("--observers", "16", 0, 16), 16);
  EXPECT_EQ(parse_domain("0"), 0);
  EXPECT_THROW(parse_int_in("--observers", "1.5", 0, 16), std::invalid_argument);
  try {
    parse_int_in("--observers", "one", 0, 16);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--observers: expected 0..16, got 'one'");
  }
}

// Comma lists drop empty items.
TEST(SplitList, DropsEmptyItems) {
  EXPECT_EQ(split_list("imu,,pose,"), (Args{"imu", "pose"}));
  EXPECT_TRUE(split_list("").empty());
}
}  // namespace
}  // namespace mavstack::tools
