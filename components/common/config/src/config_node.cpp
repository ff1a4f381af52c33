#include "mavstack/config/config_node.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace mavstack::config {
namespace {

// Bounds on what a config may be, so that hostile text cannot make a walk over it recurse or run
// without end: levels of nested maps/sequences, and nodes counted with every alias expanded (a
// few hundred bytes of nested aliases, the "billion laughs", expand to 9^9 nodes).
constexpr int kMaxDepth = 64;
constexpr std::size_t kMaxNodes = 1000000;
const std::string kTooDeep = "nesting deeper than " + std::to_string(kMaxDepth) + " levels";
const std::string kTooMany =
    "more than " + std::to_string(kMaxNodes) + " nodes with aliases expanded";

// yaml-cpp marks are 0-based and -1 when unknown; ConfigError uses 1-based and 0.
int one_based(int zero_based) { return zero_based >= 0 ? zero_based + 1 : 0; }

std::string format_what(const std::string& file, int line, int column, const std::string& key_path,
                        const std::string& reason) {
  std::string text = file;
  if (line > 0) {
    text += ':' + std::to_string(line);
    if (column > 0) {
      text += ':' + std::to_string(column);
    }
  }
  text += ": ";
  if (!key_path.empty()) {
    text += key_path + ": ";
  }
  return text + reason;
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + '.' + key;
}

// A YAML 1.2 number, including the non-finite spellings .nan/.inf (so that they can be named
// in "expected a finite number"). from_chars: locale-independent, rejects trailing text.
std::optional<double> parse_number(std::string_view text) {
  std::string_view digits = text;
  bool negative = false;
  if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) {
    negative = digits[0] == '-';
    digits.remove_prefix(1);
  }
  if (digits == ".nan" || digits == ".NaN" || digits == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (digits == ".inf" || digits == ".Inf" || digits == ".INF") {
    return negative ? -std::numeric_limits<double>::infinity()
                    : std::numeric_limits<double>::infinity();
  }
  if (digits.empty() || digits[0] == '+' || digits[0] == '-') {
    return std::nullopt;
  }
  double value = 0.0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (ptr != end) {
    return std::nullopt;
  }
  if (ec == std::errc::result_out_of_range) {
    value = std::numeric_limits<double>::infinity();  // e.g. 1e999; reported as not finite
  } else if (ec != std::errc{}) {
    return std::nullopt;
  }
  return negative ? -value : value;
}

// What was found, for "expected X, got <describe>": numbers bare, other scalars quoted.
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return parse_number(node.Scalar()) ? node.Scalar() : '\'' + node.Scalar() + '\'';
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

// Linear scan rather than operator[]: that throws on scalars and does not give the key's mark.
YAML::const_iterator find_entry(const YAML::Node& map, const std::string& key) {
  YAML::const_iterator it = map.begin();
  for (; it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      break;
    }
  }
  return it;
}

double read_double(const ConfigNode& node, const YAML::Node& yaml) {
  const std::optional<double> value = yaml.IsScalar() ? parse_number(yaml.Scalar()) : std::nullopt;
  if (!value) {
    node.fail("expected a number, got " + describe(yaml));
  }
  if (!std::isfinite(*value)) {
    node.fail("expected a finite number, got " + yaml.Scalar());
  }
  return *value;
}

// Integers must be written as integers: 2.5 and 2.0 are both rejected, then range-checked.
template <class T>
T read_integer(const ConfigNode& node, const YAML::Node& yaml) {
  if (!yaml.IsScalar()) {
    node.fail("expected an integer, got " + describe(yaml));
  }
  std::string_view digits = yaml.Scalar();
  bool negative = false;
  if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) {
    negative = digits[0] == '-';
    digits.remove_prefix(1);
  }
  std::uint64_t magnitude = 0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, magnitude);
  if (digits.empty() || ptr != end || ec == std::errc::invalid_argument) {
    node.fail("expected an integer, got " + describe(yaml));
  }
  constexpr T kMin = std::numeric_limits<T>::min();
  constexpr T kMax = std::numeric_limits<T>::max();
  // |kMin| computed without overflowing T; 0 for unsigned types.
  constexpr std::uint64_t kMinMagnitude =
      std::numeric_limits<T>::is_signed ? static_cast<std::uint64_t>(-(kMin + 1)) + 1 : 0;
  const bool in_range =
      ec == std::errc{} &&
      (negative ? magnitude <= kMinMagnitude : magnitude <= static_cast<std::uint64_t>(kMax));
  if (!in_range) {
    node.fail("expected an integer in [" + std::to_string(kMin) + ", " + std::to_string(kMax) +
              "], got " + yaml.Scalar());
  }
  if (negative && magnitude > 0) {
    // -(magnitude - 1) - 1 reaches kMin without overflow.
    return static_cast<T>(-static_cast<std::int64_t>(magnitude - 1) - 1);
  }
  return static_cast<T>(magnitude);
}

template <class T>
std::vector<T> read_vector(const ConfigNode& node, const YAML::Node& yaml) {
  if (!yaml.IsSequence()) {
    node.fail("expected a sequence, got " + describe(yaml));
  }
  std::vector<T> values;
  values.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    values.push_back(node.at(i).as<T>());
  }
  return values;
}

template <int N>
Eigen::Matrix<double, N, 1> read_fixed(const ConfigNode& node, const YAML::Node& yaml) {
  if (!yaml.IsSequence()) {
    node.fail("expected a sequence of " + std::to_string(N) + " numbers, got " + describe(yaml));
  }
  if (node.size() != static_cast<std::size_t>(N)) {
    node.fail("expected " + std::to_string(N) + " numbers, got " + std::to_string(node.size()));
  }
  Eigen::Matrix<double, N, 1> values;
  for (int i = 0; i < N; ++i) {
    values(i) = node.at(static_cast<std::size_t>(i)).as<double>();
  }
  return values;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key_path,
                         std::string reason)
    : std::runtime_error(format_what(file, line, column, key_path, reason)),
      file_(std::move(file)),
      line_(line),
      column_(line > 0 ? column : 0),
      key_path_(std::move(key_path)),
      reason_(std::move(reason)) {}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path, YAML::Mark mark)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      line_(one_based(mark.line)),
      column_(line_ > 0 ? one_based(mark.column) : 0) {}

ConfigNode::ConfigNode(const ConfigNode& other) = default;
ConfigNode::ConfigNode(ConfigNode&& other) = default;
ConfigNode::~ConfigNode() = default;

ConfigNode ConfigNode::parse(const std::string& text, const std::string& name) {
  // Initialized once: assigning to a YAML::Node that refers to a tree rewrites that tree.
  const YAML::Node root = [&] {
    try {
      return YAML::Load(text);
    } catch (const YAML::DeepRecursion& e) {
      // yaml-cpp's own guard (500 levels in Debian's 0.7), worded "bad file": say what it means.
      throw ConfigError(name, one_based(e.mark.line), one_based(e.mark.column), "", kTooDeep);
    } catch (const YAML::Exception& e) {
      throw ConfigError(name, one_based(e.mark.line), one_based(e.mark.column), "",
                        "invalid YAML: " + e.msg);
    }
  }();
  ConfigNode node(root, name, "", root.Mark());
  node.check_tree();
  return node;
}

ConfigNode ConfigNode::load_file(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    throw ConfigError(path, 0, 0, "", "cannot read file: is a directory");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw ConfigError(path, 0, 0, "",
                      std::string("cannot open file") +
                          (error != 0 ? std::string(": ") + std::strerror(error) : ""));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& name) {
  return parse(text, name);
}

namespace {
// A new map holding base's entries and overlay's over them; untouched subtrees are shared, not copied,
// so they keep their identity (and with it the name of the text they came from). The overlay's subtrees
// that went in are appended to `grafted`.
// Bounded like TreeCheck: the recursion follows maps present in both, counted in *visited, and
// errors are reported at `at` (the overlay's root).
YAML::Node merge_maps(const YAML::Node& base, const YAML::Node& overlay, std::vector<YAML::Node>* grafted,
                      const ConfigNode& at, int depth, std::size_t* visited) {
  if (depth >= kMaxDepth) at.fail(kTooDeep);
  *visited += base.size() + overlay.size();
  if (*visited > kMaxNodes) at.fail(kTooMany);
  YAML::Node out(YAML::NodeType::Map);
  const auto graft = [&](const std::string& key, const YAML::Node& value) {
    out[key] = value;
    grafted->push_back(value);
  };
  if (base.IsMap()) {
    for (auto it = base.begin(); it != base.end(); ++it) {
      const std::string& key = it->first.Scalar();
      const YAML::Node over = overlay[key];
      if (!over) {
        out[key] = it->second;
      } else if (over.IsMap() && it->second.IsMap()) {
        out[key] = merge_maps(it->second, over, grafted, at, depth + 1, visited);
      } else {
        graft(key, over);
      }
    }
  }
  for (auto it = overlay.begin(); it != overlay.end(); ++it) {
    if (!(base.IsMap() && base[it->first.Scalar()])) graft(it->first.Scalar(), it->second);
  }
  return out;
}
}  // namespace

ConfigNode ConfigNode::merged(const ConfigNode& base, const ConfigNode& overlay) {
  if (!base.is_map() && !base.is_null()) base.fail("expected a map to apply settings to, got " + describe(base.node_));
  if (!overlay.is_map() && !overlay.is_null()) overlay.fail("expected a map, got " + describe(overlay.node_));
  std::vector<YAML::Node> grafted;
  std::size_t visited = 0;
  const YAML::Node tree = overlay.is_null() ? YAML::Node(base.node_)
                                            : merge_maps(base.node_, overlay.node_, &grafted, overlay, 0, &visited);
  ConfigNode out(tree, base.file_, base.path_, base.node_.Mark());
  auto grafts = std::make_shared<Grafts>();
  if (base.grafts_) *grafts = *base.grafts_;
  if (overlay.grafts_) grafts->insert(grafts->end(), overlay.grafts_->begin(), overlay.grafts_->end());
  for (const YAML::Node& g : grafted) grafts->emplace_back(g, overlay.file_of(g));
  out.grafts_ = std::move(grafts);
  return out;
}

const std::string& ConfigNode::file_of(const YAML::Node& node) const {
  if (grafts_) {
    for (const auto& [n, file] : *grafts_) {
      if (n.is(node)) return file;
    }
  }
  return file_;
}

ConfigNode ConfigNode::derived(const YAML::Node& node, std::string path, YAML::Mark mark) const {
  ConfigNode out(node, file_of(node), std::move(path), mark);
  out.grafts_ = grafts_;
  return out;
}

namespace {
// One walk over a parsed tree as its readers see it, aliases expanded, that rejects what no reader
// could use: non-scalar or repeated keys, an alias inside the node it names, nesting deeper than
// kMaxDepth, more than kMaxNodes nodes. Each step costs O(kMaxDepth) and there are at most
// kMaxNodes of them; the key path is only spelled out for the error.
class TreeCheck {
 public:
  explicit TreeCheck(const std::string& file) : file_(file) {}

  // `mark` locates `node`; `alias_mark` the alias, should `node` be one (an alias has no mark of
  // its own: it is its anchor's node): its key in a map, the sequence it is an element of.
  void visit(const YAML::Node& node, const YAML::Mark& mark, const YAML::Mark& alias_mark) {
    if (++visited_ > kMaxNodes) fail(mark, kTooMany);
    if (!node.IsMap() && !node.IsSequence()) return;
    for (const YAML::Node& ancestor : ancestors_) {
      // Only an alias can make a node its own descendant.
      if (ancestor.is(node)) fail(alias_mark, "recursive alias (refers to a map or sequence containing it)");
    }
    if (ancestors_.size() >= static_cast<std::size_t>(kMaxDepth)) fail(mark, kTooDeep);
    ancestors_.push_back(node);
    if (node.IsMap()) {
      if (first_visit(node)) check_keys(node);
      for (auto it = node.begin(); it != node.end(); ++it) {
        segments_.push_back({&it->first.Scalar(), 0});
        // At the key: an alias's value carries its anchor's mark, somewhere else.
        visit(it->second, it->first.Mark(), it->first.Mark());
        segments_.pop_back();
      }
    } else {
      std::size_t i = 0;
      for (auto it = node.begin(); it != node.end(); ++it, ++i) {
        segments_.push_back({nullptr, i});
        visit(*it, it->Mark().is_null() ? node.Mark() : it->Mark(), node.Mark());
        segments_.pop_back();
      }
    }
    ancestors_.pop_back();
  }

 private:
  struct Segment {
    const std::string* key;  // nullptr: a sequence element
    std::size_t index;
  };

  // True the first time `map` is reached: an aliased map is visited once per alias, its keys
  // are checked once. Parsed nodes are told apart by their position (pos), then by identity.
  bool first_visit(const YAML::Node& map) {
    std::vector<YAML::Node>& same_position = checked_[map.Mark().pos];
    for (const YAML::Node& seen : same_position) {
      if (seen.is(map)) return false;
    }
    same_position.push_back(map);
    return true;
  }

  void check_keys(const YAML::Node& map) const {
    std::map<std::string, int> first_line;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Mark mark = it->first.Mark();
      if (!it->first.IsScalar()) fail(mark, "map keys must be scalars, got " + describe(it->first));
      const std::string& key = it->first.Scalar();
      const auto [previous, inserted] = first_line.emplace(key, one_based(mark.line));
      if (!inserted) {
        fail(mark, "duplicate key '" + key + "' (first at line " + std::to_string(previous->second) + ")");
      }
    }
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& reason) const {
    std::string path;
    for (const Segment& s : segments_) {
      path = s.key ? join(path, *s.key) : path + '[' + std::to_string(s.index) + ']';
    }
    throw ConfigError(file_, one_based(mark.line), one_based(mark.column), path, reason);
  }

  const std::string& file_;
  std::vector<YAML::Node> ancestors_;  // maps and sequences from the root down to the current node
  std::vector<Segment> segments_;      // key path of the current node
  std::size_t visited_ = 0;
  std::unordered_map<int, std::vector<YAML::Node>> checked_;  // maps whose keys were checked
};
}  // namespace

void ConfigNode::check_tree() const { TreeCheck(file_).visit(node_, node_.Mark(), node_.Mark()); }

namespace {
// Bounded like TreeCheck; false if `node` is deeper or larger than a parsed tree can be.
bool set_flow_style(YAML::Node node, int depth, std::size_t* visited) {
  if (++*visited > kMaxNodes) return false;
  if (node.IsMap() || node.IsSequence()) {
    if (depth >= kMaxDepth) return false;
    node.SetStyle(YAML::EmitterStyle::Flow);  // the parsed style wins over the emitter's otherwise
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!set_flow_style(node.IsMap() ? it->second : *it, depth + 1, visited)) return false;
    }
  }
  return true;
}
}  // namespace

std::string ConfigNode::to_flow_yaml() const {
  const YAML::Node copy = YAML::Clone(node_);  // keeps aliases as shared nodes: no expansion
  std::size_t visited = 0;
  if (!set_flow_style(copy, 0, &visited)) fail(kTooDeep + " or " + kTooMany);
  YAML::Emitter out;
  out << copy;
  return out.c_str();
}

bool ConfigNode::is_map() const { return node_.IsMap(); }
bool ConfigNode::is_sequence() const { return node_.IsSequence(); }
bool ConfigNode::is_scalar() const { return node_.IsScalar(); }
bool ConfigNode::is_null() const { return node_.IsNull(); }

std::size_t ConfigNode::size() const {
  return node_.IsMap() || node_.IsSequence() ? node_.size() : 0;
}

bool ConfigNode::has(const std::string& key) const {
  return node_.IsMap() && find_entry(node_, key) != node_.end();
}

ConfigNode ConfigNode::child(const std::string& key) const {
  if (!node_.IsMap()) {
    fail("expected a map with key '" + key + "', got " + describe(node_));
  }
  const YAML::const_iterator entry = find_entry(node_, key);
  if (entry == node_.end()) {
    fail("missing required key '" + key + "'");
  }
  // An empty value's mark points at the next token, possibly lines below; the key is exact.
  const YAML::Mark mark = entry->second.IsNull() ? entry->first.Mark() : entry->second.Mark();
  return derived(entry->second, join(path_, key), mark);
}

ConfigNode ConfigNode::at(std::size_t i) const {
  if (!node_.IsSequence()) {
    fail("expected a sequence, got " + describe(node_));
  }
  if (i >= node_.size()) {
    fail("index " + std::to_string(i) + " out of range for a sequence of " +
         std::to_string(node_.size()));
  }
  const YAML::Node element = node_[i];
  return derived(element, path_ + '[' + std::to_string(i) + ']', element.Mark());
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_.IsMap()) {
    fail("expected a map, got " + describe(node_));
  }
  std::vector<std::string> result;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    result.push_back(it->first.Scalar());
  }
  return result;
}

void ConfigNode::reject_unknown_keys(std::initializer_list<std::string_view> known) const {
  reject_unknown_keys(std::vector<std::string_view>(known));
}

void ConfigNode::reject_unknown_keys(const std::vector<std::string_view>& known) const {
  if (!node_.IsMap()) {
    fail("expected a map, got " + describe(node_));
  }
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string& key = it->first.Scalar();
    if (std::find(known.begin(), known.end(), key) != known.end()) {
      continue;
    }
    std::string list;
    for (const std::string_view name : known) {
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    // A merged map's keys are new nodes without a position: the value's is on the same line.
    const YAML::Mark mark = it->first.Mark().is_null() ? it->second.Mark() : it->first.Mark();
    throw ConfigError(file_of(it->second), one_based(mark.line), one_based(mark.column), path_,
                      "unknown key '" + key + "' (known: " + (list.empty() ? "none" : list) + ")");
  }
}

void ConfigNode::check(bool condition, const std::string& key, const std::string& reason) const {
  if (condition) {
    return;
  }
  if (has(key)) {
    child(key).fail(reason);
  }
  throw ConfigError(file_, line_, column_, join(path_, key), reason);
}

double ConfigNode::read_in_range(const std::string& key, double lo, double hi,
                                 const std::string& unit) const {
  const double value = read_required<double>(key);
  const auto number = [](double x) {
    std::ostringstream text;
    text << x;
    return text.str();
  };
  check(value >= lo && value <= hi, key,
        "must be in [" + number(lo) + ", " + number(hi) + "]" + (unit.empty() ? "" : " " + unit) +
            ", got " + number(value));
  return value;
}

bool ConfigNode::read_optional_in_range(const std::string& key, double* out, double lo, double hi,
                                        const std::string& unit) const {
  if (!has(key)) {
    return false;
  }
  *out = read_in_range(key, lo, hi, unit);
  return true;
}

void ConfigNode::fail(const std::string& reason) const {
  throw ConfigError(file_, line_, column_, path_, reason);
}

// as<T>: each Reader is a nested class, so it may read node_.
template <class T>
T ConfigNode::as() const {
  return Reader<T>::read(*this);
}

template <>
struct ConfigNode::Reader<double> {
  static double read(const ConfigNode& n) { return read_double(n, n.node_); }
};
template <>
struct ConfigNode::Reader<float> {
  static float read(const ConfigNode& n) {
    const double value = read_double(n, n.node_);
    if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
      n.fail("expected a number within float range, got " + n.node_.Scalar());
    }
    return static_cast<float>(value);
  }
};
template <>
struct ConfigNode::Reader<int> {
  static int read(const ConfigNode& n) { return read_integer<int>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<unsigned> {
  static unsigned read(const ConfigNode& n) { return read_integer<unsigned>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<std::int64_t> {
  static std::int64_t read(const ConfigNode& n) { return read_integer<std::int64_t>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<std::uint64_t> {
  static std::uint64_t read(const ConfigNode& n) { return read_integer<std::uint64_t>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<bool> {
  // YAML 1.1's yes/no/on/off are rejected: "no" silently meaning false is a classic trap.
  static bool read(const ConfigNode& n) {
    if (n.node_.IsScalar() && (n.node_.Scalar() == "true" || n.node_.Scalar() == "false")) {
      return n.node_.Scalar() == "true";
    }
    n.fail("expected true or false, got " + describe(n.node_));
  }
};
template <>
struct ConfigNode::Reader<std::string> {
  static std::string read(const ConfigNode& n) {
    if (!n.node_.IsScalar()) {
      n.fail("expected a string, got " + describe(n.node_));
    }
    return n.node_.Scalar();
  }
};
template <>
struct ConfigNode::Reader<std::vector<double>> {
  static std::vector<double> read(const ConfigNode& n) { return read_vector<double>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<std::vector<int>> {
  static std::vector<int> read(const ConfigNode& n) { return read_vector<int>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<std::vector<std::string>> {
  static std::vector<std::string> read(const ConfigNode& n) {
    return read_vector<std::string>(n, n.node_);
  }
};
template <>
struct ConfigNode::Reader<Eigen::Vector2d> {
  static Eigen::Vector2d read(const ConfigNode& n) { return read_fixed<2>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<Eigen::Vector3d> {
  static Eigen::Vector3d read(const ConfigNode& n) { return read_fixed<3>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<Eigen::Vector4d> {
  static Eigen::Vector4d read(const ConfigNode& n) { return read_fixed<4>(n, n.node_); }
};
template <>
struct ConfigNode::Reader<Eigen::Matrix3d> {
  // Either 3 rows of 3 numbers, [[a, b, c], [d, e, f], [g, h, i]], or 9 numbers row-major.
  static Eigen::Matrix3d read(const ConfigNode& n) {
    if (!n.node_.IsSequence()) {
      n.fail("expected a 3x3 matrix (3 rows of 3 numbers, or 9 numbers), got " + describe(n.node_));
    }
    Eigen::Matrix3d matrix;
    if (n.size() > 0 && n.at(0).is_sequence()) {
      if (n.size() != 3) {
        n.fail("expected 3 rows of 3 numbers, got " + std::to_string(n.size()) +
               (n.size() == 1 ? " row" : " rows"));
      }
      for (int r = 0; r < 3; ++r) {
        matrix.row(r) = n.at(static_cast<std::size_t>(r)).as<Eigen::Vector3d>().transpose();
      }
      return matrix;
    }
    if (n.size() != 9) {
      n.fail("expected 9 numbers or 3 rows of 3 numbers, got " + std::to_string(n.size()));
    }
    for (int i = 0; i < 9; ++i) {
      matrix(i / 3, i % 3) = n.at(static_cast<std::size_t>(i)).as<double>();
    }
    return matrix;
  }
};

template double ConfigNode::as<double>() const;
template float ConfigNode::as<float>() const;
template int ConfigNode::as<int>() const;
template unsigned ConfigNode::as<unsigned>() const;
template std::int64_t ConfigNode::as<std::int64_t>() const;
template std::uint64_t ConfigNode::as<std::uint64_t>() const;
template bool ConfigNode::as<bool>() const;
template std::string ConfigNode::as<std::string>() const;
template std::vector<double> ConfigNode::as<std::vector<double>>() const;
template std::vector<int> ConfigNode::as<std::vector<int>>() const;
template std::vector<std::string> ConfigNode::as<std::vector<std::string>>() const;
template Eigen::Vector2d ConfigNode::as<Eigen::Vector2d>() const;
template Eigen::Vector3d ConfigNode::as<Eigen::Vector3d>() const;
template Eigen::Vector4d ConfigNode::as<Eigen::Vector4d>() const;
template Eigen::Matrix3d ConfigNode::as<Eigen::Matrix3d>() const;

std::string ConfigNode::resolve_path(const std::string& path) const {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(file()).parent_path() / path).lexically_normal().string();
}

}  // namespace mavstack::config
