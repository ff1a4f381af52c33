#include "mavstack/config/config_node.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

namespace mavstack::config {
namespace {

using ::testing::HasSubstr;

constexpr const char* kName = "t.yaml";

// what() of the ConfigError thrown by `f`, so a test compares the whole message at once.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no ConfigError thrown>";
}

// One bad value per line; line/column constants below are counted by hand from this text
// (columns are where the value starts; "mass: " is 6 characters, so .nan is at column 7).
constexpr const char* kBadValues = R"(mass: .nan
speed: .inf
count: 2.5
index: -3
flag: yes
k_w: [1, 2]
name: {a: 1}
list: abc
inertia: [[1, 0, 0], [0, 1], [0, 0, 1]]
flat: [1, 2, 3, 4]
number: {x: 1}
vehicle:
  rotor:
    spins: [1, -1, x]
)";

const ConfigNode& bad_values() {
  static const ConfigNode root = ConfigNode::load_string(kBadValues, kName);
  return root;
}

// ConfigError formats like a compiler error and leaves out parts that are unknown.
TEST(ConfigError, WhatReadsLikeACompilerError) {
  const ConfigError full("deploy/vehicles/firefly.yaml", 23, 9, "rate_control.k_w",
                         "expected 3 numbers, got 2");
  EXPECT_STREQ(full.what(),
               "deploy/vehicles/firefly.yaml:23:9: rate_control.k_w: expected 3 numbers, got 2");
  EXPECT_EQ(full.file(), "deploy/vehicles/firefly.yaml");
  EXPECT_EQ(full.line(), 23);
  EXPECT_EQ(full.column(), 9);
  EXPECT_EQ(full.key_path(), "rate_control.k_w");
  EXPECT_EQ(full.reason(), "expected 3 numbers, got 2");

  EXPECT_STREQ(ConfigError("a.yaml", 1, 1, "", "bad").what(), "a.yaml:1:1: bad");
  EXPECT_STREQ(ConfigError("a.yaml", 0, 0, "", "cannot open file").what(),
               "a.yaml: cannot open file");
  EXPECT_STREQ(ConfigError("a.yaml", 4, 0, "x", "bad").what(), "a.yaml:4: x: bad");
}

// Every supported type reads the values it should.
TEST(ConfigNodeAs, ReadsEverySupportedType) {
  const ConfigNode root = ConfigNode::load_string(R"(rate: 2.5
ratio: -0.25
count: -7
level: 3
big: 18446744073709551615
small: -9223372036854775808
flag: true
off: false
name: firefly
gains: [1, 2.5, -3e2]
ids: [1, 2, 3]
words: [a, b]
v2: [1, 2]
v3: [1, 2, 3]
v4: [1, 2, 3, 4]
rows: [[1, 2, 3], [4, 5, 6], [7, 8, 9]]
flat: [1, 2, 3, 4, 5, 6, 7, 8, 9]
)",
                                                  kName);
  EXPECT_EQ(root.read_required<double>("rate"), 2.5);
  EXPECT_EQ(root.read_required<float>("ratio"), -0.25F);
  EXPECT_EQ(root.read_required<int>("count"), -7);
  EXPECT_EQ(root.read_required<unsigned>("level"), 3U);
  EXPECT_EQ(root.read_required<std::uint64_t>("big"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(root.read_required<std::int64_t>("small"), std::numeric_limits<std::int64_t>::min());
  EXPECT_TRUE(root.read_required<bool>("flag"));
  EXPECT_FALSE(root.read_required<bool>("off"));
  EXPECT_EQ(root.read_required<std::string>("name"), "firefly");
  EXPECT_EQ(root.read_required<std::vector<double>>("gains"), (std::vector<double>{1, 2.5, -300}));
  EXPECT_EQ(root.read_required<std::vector<int>>("ids"), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(root.read_required<std::vector<std::string>>("words"),
            (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(root.read_required<Eigen::Vector2d>("v2"), Eigen::Vector2d(1, 2));
  EXPECT_EQ(root.read_required<Eigen::Vector3d>("v3"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(root.read_required<Eigen::Vector4d>("v4"), Eigen::Vector4d(1, 2, 3, 4));
  Eigen::Matrix3d expected;
  expected << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  EXPECT_EQ(root.read_required<Eigen::Matrix3d>("rows"), expected);
  EXPECT_EQ(root.read_required<Eigen::Matrix3d>("flat"), expected);  // row-major
}

// Non-finite numbers are rejected and named as written.
TEST(ConfigNodeAs, RejectsNonFiniteNumbers) {
  EXPECT_EQ(error_of([] { bad_values().read_required<double>("mass"); }),
            "t.yaml:1:7: mass: expected a finite number, got .nan");
  EXPECT_EQ(error_of([] { bad_values().read_required<double>("speed"); }),
            "t.yaml:2:8: speed: expected a finite number, got .inf");
  EXPECT_EQ(error_of([] { ConfigNode::load_string("x: 1e39", kName).read_required<float>("x"); }),
            "t.yaml:1:4: x: expected a number within float range, got 1e39");
}

// Integers must be written without a fraction and fit the type.
TEST(ConfigNodeAs, RejectsFractionsNegativesAndOverflowForIntegers) {
  EXPECT_EQ(error_of([] { bad_values().read_required<int>("count"); }),
            "t.yaml:3:8: count: expected an integer, got 2.5");
  EXPECT_EQ(error_of([] { bad_values().read_required<std::uint64_t>("index"); }),
            "t.yaml:4:8: index: expected an integer in [0, 18446744073709551615], got -3");
  EXPECT_EQ(error_of([] { bad_values().read_required<unsigned>("index"); }),
            "t.yaml:4:8: index: expected an integer in [0, 4294967295], got -3");
  EXPECT_EQ(
      error_of([] { ConfigNode::load_string("x: 3000000000", kName).read_required<int>("x"); }),
      "t.yaml:1:4: x: expected an integer in [-2147483648, 2147483647], got 3000000000");
}

// Only true/false are booleans; YAML 1.1's yes/no are not.
TEST(ConfigNodeAs, RejectsYesAsBool) {
  EXPECT_EQ(error_of([] { bad_values().read_required<bool>("flag"); }),
            "t.yaml:5:7: flag: expected true or false, got 'yes'");
}

// Fixed-size vectors and matrices say how many numbers they needed and got.
TEST(ConfigNodeAs, RejectsWrongSizesForFixedVectorsAndMatrices) {
  EXPECT_EQ(error_of([] { bad_values().read_required<Eigen::Vector3d>("k_w"); }),
            "t.yaml:6:6: k_w: expected 3 numbers, got 2");
  // Row 1 of inertia starts at column 22: "inertia: [[1, 0, 0], " is 21 characters.
  EXPECT_EQ(error_of([] { bad_values().read_required<Eigen::Matrix3d>("inertia"); }),
            "t.yaml:9:22: inertia[1]: expected 3 numbers, got 2");
  EXPECT_EQ(error_of([] { bad_values().read_required<Eigen::Matrix3d>("flat"); }),
            "t.yaml:10:7: flat: expected 9 numbers or 3 rows of 3 numbers, got 4");
  EXPECT_EQ(error_of([] {
              ConfigNode::load_string("m: [[1, 2, 3]]", kName).read_required<Eigen::Matrix3d>("m");
            }),
            "t.yaml:1:4: m: expected 3 rows of 3 numbers, got 1 row");
  EXPECT_EQ(
      error_of([] { ConfigNode::load_string("m: 5", kName).read_required<Eigen::Matrix3d>("m"); }),
      "t.yaml:1:4: m: expected a 3x3 matrix (3 rows of 3 numbers, or 9 numbers), got 5");
  EXPECT_EQ(error_of([] { bad_values().read_required<Eigen::Vector4d>("list"); }),
            "t.yaml:8:7: list: expected a sequence of 4 numbers, got 'abc'");
}

// A node of the wrong kind is described: maps and sequences by kind, scalars quoted.
TEST(ConfigNodeAs, NamesTheWrongKind) {
  EXPECT_EQ(error_of([] { bad_values().read_required<double>("number"); }),
            "t.yaml:11:9: number: expected a number, got a map");
  EXPECT_EQ(error_of([] { bad_values().read_required<std::string>("name"); }),
            "t.yaml:7:7: name: expected a string, got a map");
  EXPECT_EQ(error_of([] { bad_values().read_required<std::vector<double>>("list"); }),
            "t.yaml:8:7: list: expected a sequence, got 'abc'");
  EXPECT_EQ(error_of([] { bad_values().read_required<double>("k_w"); }),
            "t.yaml:6:6: k_w: expected a number, got a sequence");
}

// An empty value is null, located at its key (its own mark points at the next line).
TEST(ConfigNodeAs, LocatesEmptyValueAtItsKey) {
  EXPECT_EQ(
      error_of([] { ConfigNode::load_string("a:\nb: 1\n", kName).read_required<double>("a"); }),
      "t.yaml:1:1: a: expected a number, got null");
}

// Key paths name nested maps and sequence indices; the location is the element itself.
TEST(ConfigNodePath, IncludesNestedKeysAndIndices) {
  // "    spins: [1, -1, " is 19 characters, so x is at column 20.
  EXPECT_EQ(error_of([] {
              bad_values().child("vehicle").child("rotor").read_required<std::vector<int>>("spins");
            }),
            "t.yaml:14:20: vehicle.rotor.spins[2]: expected an integer, got 'x'");
  // "  - {position: " is 15 characters, so the sequence starts at column 16.
  const ConfigNode root =
      ConfigNode::load_string("rotors:\n  - {position: [1, 2], spin: 1}\n", kName);
  EXPECT_EQ(root.child("rotors").at(0).key_path(), "rotors[0]");
  EXPECT_EQ(
      error_of([&] { root.child("rotors").at(0).read_required<Eigen::Vector3d>("position"); }),
      "t.yaml:2:16: rotors[0].position: expected 3 numbers, got 2");
  EXPECT_EQ(error_of([&] { root.child("rotors").at(1); }),
            "t.yaml:2:3: rotors: index 1 out of range for a sequence of 1");
}

// A missing required key is reported at the map that should contain it.
TEST(ConfigNodeLookup, MissingRequiredKeyIsReportedAtTheMap) {
  EXPECT_EQ(error_of([] { bad_values().child("vehicle").read_required<double>("mass"); }),
            "t.yaml:13:3: vehicle: missing required key 'mass'");
  EXPECT_EQ(error_of([] { bad_values().child("list").child("x"); }),
            "t.yaml:8:7: list: expected a map with key 'x', got 'abc'");
}

// Unknown keys are reported at their own line with the list of known keys.
TEST(ConfigNodeLookup, UnknownKeyIsReportedAtTheKey) {
  const ConfigNode root =
      ConfigNode::load_string("rate_control:\n  k_w: [1, 2, 3]\n  k_ww: [1, 2, 3]\n", kName);
  EXPECT_NO_THROW(root.reject_unknown_keys({"rate_control"}));
  EXPECT_EQ(error_of([&] {
              root.child("rate_control").reject_unknown_keys({"k_w", "command_timeout_s"});
            }),
            "t.yaml:3:3: rate_control: unknown key 'k_ww' (known: k_w, command_timeout_s)");
  EXPECT_EQ(error_of([] { bad_values().child("list").reject_unknown_keys({"a"}); }),
            "t.yaml:8:7: list: expected a map, got 'abc'");
}

// check() points at the offending child when present, else at the map, with the key in the path.
TEST(ConfigNodeCheck, LocatesTheChildOrTheMap) {
  EXPECT_NO_THROW(bad_values().check(true, "mass", "unused"));
  EXPECT_EQ(error_of([] { bad_values().check(false, "mass", "must be > 0"); }),
            "t.yaml:1:7: mass: must be > 0");
  EXPECT_EQ(error_of([] { bad_values().child("vehicle").check(false, "gravity", "is needed"); }),
            "t.yaml:13:3: vehicle.gravity: is needed");
  EXPECT_EQ(error_of([] { bad_values().fail("whole file is wrong"); }),
            "t.yaml:1:1: whole file is wrong");
}

// read_optional leaves the default alone when the key is absent.
TEST(ConfigNodeLookup, ReadOptionalKeepsDefaultWhenAbsent) {
  const ConfigNode root = ConfigNode::load_string("a: 2\n", kName);
  double value = 7.0;
  EXPECT_FALSE(root.read_optional("b", &value));
  EXPECT_EQ(value, 7.0);
  EXPECT_TRUE(root.read_optional("a", &value));
  EXPECT_EQ(value, 2.0);
  EXPECT_TRUE(root.has("a"));
  EXPECT_FALSE(root.has("b"));
  EXPECT_FALSE(root.child("a").has("a"));  // a scalar has no keys
}

// keys() keeps file order, and inspection does not change the tree.
TEST(ConfigNodeLookup, KeysKeepFileOrder) {
  const ConfigNode root = ConfigNode::load_string("b: 1\na: [1, 2]\nc: {x: 1}\n", kName);
  EXPECT_EQ(root.keys(), (std::vector<std::string>{"b", "a", "c"}));
  EXPECT_TRUE(root.is_map());
  EXPECT_EQ(root.size(), 3U);
  EXPECT_TRUE(root.child("b").is_scalar());
  EXPECT_TRUE(root.child("a").is_sequence());
  EXPECT_EQ(root.child("a").size(), 2U);
  EXPECT_FALSE(root.has("missing"));
  EXPECT_EQ(root.keys().size(), 3U);
}

// yaml-cpp keeps both copies of a repeated key; the loader rejects them at the second one.
TEST(ConfigNodeLoad, RejectsDuplicateKeys) {
  EXPECT_EQ(error_of([] { ConfigNode::load_string("mass: 1\nrotor:\n  k: 1\n  k: 2\n", kName); }),
            "t.yaml:4:3: rotor: duplicate key 'k' (first at line 3)");
}

// A syntax error keeps yaml-cpp's position: the stray ':' of " b: 2" is line 2, column 3.
TEST(ConfigNodeLoad, SyntaxErrorHasLineAndColumn) {
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a: 1\n b: 2\n", kName); }),
            "t.yaml:2:3: invalid YAML: illegal map value");
}

// An empty document is null, and using it as a map says so without inventing a line.
TEST(ConfigNodeLoad, EmptyDocumentIsNull) {
  const ConfigNode root = ConfigNode::load_string("", "e.yaml");
  EXPECT_TRUE(root.is_null());
  EXPECT_EQ(error_of([&] { root.reject_unknown_keys({"a"}); }), "e.yaml: expected a map, got null");
}

// A missing file is named in the error.
TEST(ConfigNodeLoad, MissingFileNamesTheFile) {
  const std::string path = "/nonexistent/mavstack/firefly.yaml";
  try {
    ConfigNode::load_file(path);
    FAIL() << "no ConfigError thrown";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_THAT(e.what(), HasSubstr(path + ": cannot open file"));
  }
}

// A file on disk loads, and its errors carry its path.
TEST(ConfigNodeLoad, LoadsFileAndNamesItInErrors) {
  const std::string path = ::testing::TempDir() + "config_node_test.yaml";
  {
    std::ofstream out(path);
    out << "mass: 1.5\nk_w: [1, 2]\n";
  }
  const ConfigNode root = ConfigNode::load_file(path);
  std::remove(path.c_str());
  EXPECT_EQ(root.file(), path);
  EXPECT_EQ(root.read_required<double>("mass"), 1.5);
  EXPECT_EQ(error_of([&] { root.read_required<Eigen::Vector3d>("k_w"); }),
            path + ":2:6: k_w: expected 3 numbers, got 2");
}

// Hostile YAML: an alias inside the node it names, aliases that expand exponentially and deep
// nesting are errors at a position, found with bounded work, instead of a crash or a hang.
constexpr int kMaxDepth = 64;             // levels of nesting a config may have
constexpr long kMaxNodes = 1000000;       // nodes a config may have with aliases expanded
constexpr int kLaughLevels = 9;           // 9 levels of 9 aliases: 9^9 = 387420489 nodes

std::string nested_sequences(int levels) { return std::string(levels, '[') + std::string(levels, ']'); }

// levels nested block maps, "k:" each one indented one step more; the last one is "k: 1".
std::string nested_maps(int levels) {
  std::string text;
  for (int i = 0; i < levels; ++i) text += std::string(2 * i, ' ') + (i + 1 < levels ? "k:\n" : "k: 1\n");
  return text;
}

// a: &a [x, ...], b: &b [*a, ...], ...: each line 9 aliases of the one before.
std::string billion_laughs() {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < kLaughLevels; ++level) {
    const std::string name(1, static_cast<char>('a' + level));
    const std::string previous(1, static_cast<char>('a' + level - 1));
    text += name + ": &" + name + " [";
    for (int i = 0; i < 9; ++i) text += (i > 0 ? ", *" : "*") + previous;
    text += "]\n";
  }
  return text;
}

// A sequence or map that contains itself is a recursive alias, reported at the alias's key or at
// the sequence it is an element of ("    c: [" puts that '[' at column 8).
TEST(ConfigNodeHostile, RejectsRecursiveAliases) {
  EXPECT_EQ(error_of([] { ConfigNode::load_string("&a [*a]", kName); }),
            "t.yaml:1:1: [0]: recursive alias (refers to a map or sequence containing it)");
  // "a: &x {" is 7 characters: the key b of the alias is at column 8.
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a: &x {b: *x}", kName); }),
            "t.yaml:1:8: a.b: recursive alias (refers to a map or sequence containing it)");
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a:\n  b: &x\n    c: [1, *x]\n", kName); }),
            "t.yaml:3:8: a.b.c[1]: recursive alias (refers to a map or sequence containing it)");
}

// Aliases that are not recursive still read, and a map reached twice is checked once.
TEST(ConfigNodeHostile, AcceptsSharedAliases) {
  const ConfigNode root = ConfigNode::load_string("a: &x {b: 1}\nc: [*x, *x]\nd: *x\n", kName);
  EXPECT_EQ(root.child("d").read_required<int>("b"), 1);
  EXPECT_EQ(root.child("c").at(1).read_required<int>("b"), 1);
  EXPECT_EQ(ConfigNode::load_string(root.child("c").to_flow_yaml(), "flow").at(0).read_required<int>("b"), 1);
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a: &x {b: 1, b: 2}\nc: *x\n", kName); }),
            "t.yaml:1:14: a: duplicate key 'b' (first at line 1)");
}

// 387420489 nodes through aliases: the walk stops at kMaxNodes and says so at a line.
TEST(ConfigNodeHostile, RejectsBillionLaughs) {
  try {
    ConfigNode::load_string(billion_laughs(), kName);
    FAIL() << "no ConfigError thrown";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), kName);
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.reason(), "more than " + std::to_string(kMaxNodes) + " nodes with aliases expanded");
  }
}

// kMaxDepth levels of sequences or maps load; one more is an error naming the key path.
TEST(ConfigNodeHostile, BoundsNestingDepth) {
  EXPECT_NO_THROW(ConfigNode::load_string(nested_sequences(kMaxDepth), kName));
  EXPECT_NO_THROW(ConfigNode::load_string(nested_maps(kMaxDepth), kName));
  const std::string deep = "nesting deeper than " + std::to_string(kMaxDepth) + " levels";
  std::string path;
  for (int i = 0; i < kMaxDepth; ++i) path += "[0]";
  // The 65th '[' is at column 65.
  EXPECT_EQ(error_of([] { ConfigNode::load_string(nested_sequences(kMaxDepth + 1), kName); }),
            "t.yaml:1:65: " + path + ": " + deep);
  // The 65th map is the value of the 64th key "k", at line 64, column 2 * 63 + 1.
  std::string keys = "k";
  for (int i = 1; i < kMaxDepth; ++i) keys += ".k";
  EXPECT_EQ(error_of([] { ConfigNode::load_string(nested_maps(kMaxDepth + 1), kName); }),
            "t.yaml:64:127: " + keys + ": " + deep);
}

// Far deeper text stops in yaml-cpp's own depth guard (it says "bad file"): reported as nesting.
TEST(ConfigNodeHostile, DeepTextStopsInTheParser) {
  constexpr int kBrackets = 100000;
  try {
    ConfigNode::load_string(std::string(kBrackets, '['), kName);
    FAIL() << "no ConfigError thrown";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), kName);
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.reason(), "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
  }
}

// The same bounds hold for files, whose path the errors name.
TEST(ConfigNodeHostile, FileErrorsNameTheFile) {
  const std::string path = ::testing::TempDir() + "config_node_hostile_test.yaml";
  const auto error_for = [&](const std::string& text) {
    {
      std::ofstream out(path);
      out << text;
    }
    const std::string what = error_of([&] { ConfigNode::load_file(path); });
    std::remove(path.c_str());
    return what;
  };
  EXPECT_EQ(error_for("a: &x {b: *x}\n"),
            path + ":1:8: a.b: recursive alias (refers to a map or sequence containing it)");
  EXPECT_THAT(error_for(billion_laughs()),
              HasSubstr(": more than " + std::to_string(kMaxNodes) + " nodes with aliases expanded"));
  EXPECT_THAT(error_for(billion_laughs()), ::testing::StartsWith(path + ":"));
}

}  // namespace
}  // namespace mavstack::config

namespace mavstack::config {
namespace {
// Relative paths in a config file are relative to that file; absolute ones stay as they are.
TEST(ConfigNodeResolvePath, RelativeToTheFileAbsoluteKept) {
  const ConfigNode node = ConfigNode::load_string("a: 1", "/deploy/processes/p.yaml");
  EXPECT_EQ(node.resolve_path("../vehicles/firefly.yaml"), "/deploy/vehicles/firefly.yaml");
  EXPECT_EQ(node.resolve_path("/abs/x.yaml"), "/abs/x.yaml");
  EXPECT_EQ(node.child("a").resolve_path("q.xml"), "/deploy/processes/q.xml");
  EXPECT_EQ(node.resolve_path(""), "");
}

// Overlay values replace, maps merge key by key, and each value still names the text it came from in
// errors and resolves its paths against it.
TEST(ConfigNodeMerged, OverlayWinsAndKeepsItsOrigin) {
  const ConfigNode base = ConfigNode::load_string("seed: 1\nwind:\n  mean: [0, 0, 0]\n  gusts: {enabled: false}\n"
                                                  "vehicle: ../v.yaml\n", "/deploy/sim/base.yaml");
  const ConfigNode over = ConfigNode::load_string("wind:\n  gusts: {enabled: tru}\nseed: 7\nextra: x\n",
                                                  "/cli/--set");
  const ConfigNode m = ConfigNode::merged(base, over);
  EXPECT_EQ(m.read_required<int>("seed"), 7);
  EXPECT_EQ(m.child("wind").read_required<Eigen::Vector3d>("mean"), Eigen::Vector3d::Zero());  // kept from base
  EXPECT_EQ(m.child("wind").child("mean").file(), "/deploy/sim/base.yaml");
  EXPECT_EQ(m.child("wind").child("mean").line(), 3);
  EXPECT_EQ(m.resolve_path(m.read_required<std::string>("vehicle")), "/deploy/v.yaml");
  EXPECT_EQ(m.child("extra").resolve_path("q.yaml"), "/cli/q.yaml");
  try {
    m.child("wind").child("gusts").read_required<bool>("enabled");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "/cli/--set");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key_path(), "wind.gusts.enabled");
  }
  try {
    m.reject_unknown_keys({"seed", "wind", "vehicle"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "/cli/--set");
    EXPECT_EQ(e.line(), 4);
  }
  // The base is not changed, and merging onto a merged node keeps the first overlay's origin.
  EXPECT_EQ(base.read_required<int>("seed"), 1);
  const ConfigNode again = ConfigNode::merged(m, ConfigNode::load_string("seed: 9", "/other"));
  EXPECT_EQ(again.child("extra").file(), "/cli/--set");
  EXPECT_EQ(again.child("seed").file(), "/other");
  EXPECT_THROW(ConfigNode::merged(ConfigNode::load_string("[1, 2]", "l.yaml"), over), ConfigError);
  // Flow YAML round-trips: what a scenario passes on as a --set value reads back the same.
  const ConfigNode flow = ConfigNode::load_string(m.child("wind").to_flow_yaml(), "flow");
  EXPECT_EQ(flow.read_required<Eigen::Vector3d>("mean"), Eigen::Vector3d::Zero());
  EXPECT_EQ(flow.child("gusts").read_required<std::string>("enabled"), "tru");
}
}  // namespace
}  // namespace mavstack::config
