#pragma once

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/node/node.h>

namespace mavstack::config {

/// A config problem located in its file, worded like a compiler error:
///   "deploy/vehicles/firefly.yaml:23:9: rate_control.k_w: expected 3 numbers, got 2".
/// Unknown parts are left out of what(): "file: reason" when the line is unknown (0),
/// "file:line:column: reason" when the key path is empty (the root).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, int column, std::string key_path, std::string reason);

  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 1-based; 0 if unknown
  int column() const { return column_; }  // 1-based; 0 if unknown
  const std::string& key_path() const { return key_path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_path_;
  std::string reason_;
};

/// A read-only view of one YAML node that knows its file and dotted key path ("a.b[2].c"), so
/// every lookup or conversion failure throws a ConfigError pointing at the offending text.
/// Holds a const YAML::Node: non-const yaml-cpp lookups insert missing keys, and
/// YAML::Node::operator= rewrites the shared tree, so ConfigNode is copyable but not assignable.
class ConfigNode {
 public:
  /// Parses a whole file. @throws ConfigError if it cannot be read, is not valid YAML (with
  /// yaml-cpp's line/column), repeats a key within one map (yaml-cpp keeps both silently), has an
  /// alias inside the node it names, nests deeper than 64 levels or, with aliases expanded, has
  /// more than 1000000 nodes (so that no walk over a loaded tree recurses or runs without end).
  static ConfigNode load_file(const std::string& path);
  /// Same as load_file for in-memory text; `name` stands in for the file name in errors.
  static ConfigNode load_string(const std::string& text, const std::string& name);
  /// `overlay` laid over `base` (both maps, or null for empty): keys of overlay replace those of base,
  /// maps are merged key by key. Every node remembers the text it came from, so errors and
  /// resolve_path() name the overlay's source for its values and the base file for the rest.
  /// @throws ConfigError at the first of the two that is neither a map nor null.
  static ConfigNode merged(const ConfigNode& base, const ConfigNode& overlay);
  // Out of line: YAML::Node's copy constructor and destructor are inline functions defined in yaml-cpp's
  // impl.h, which only the .cpp includes; used inline here they linked only while some other object
  // happened to carry a copy (a clang -O1 build of the runtime had none).
  ConfigNode(const ConfigNode& other);
  ConfigNode(ConfigNode&& other);
  ~ConfigNode();
  ConfigNode& operator=(const ConfigNode&) = delete;

  const std::string& file() const { return file_; }
  const std::string& key_path() const { return path_; }  // empty at the root
  int line() const { return line_; }                     // 1-based; 0 if unknown
  int column() const { return column_; }                 // 1-based; 0 if unknown

  /// This node as one line of flow-style YAML (`{a: 1, b: [2, 3]}`), e.g. to pass on as a --set value.
  std::string to_flow_yaml() const;

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool is_null() const;
  std::size_t size() const;  // sequence length or map size; 0 otherwise

  bool has(const std::string& key) const;  // false if this is not a map
  /// `path` as given if absolute, else relative to the folder of the file this node was read from: config
  /// files name other files relative to themselves, wherever the program runs.
  std::string resolve_path(const std::string& path) const;
  /// @throws ConfigError at this node if it is not a map or has no `key`.
  ConfigNode child(const std::string& key) const;
  /// @throws ConfigError at this node if it is not a sequence or i is out of range.
  ConfigNode at(std::size_t i) const;
  /// Map keys in file order. @throws ConfigError if this is not a map.
  std::vector<std::string> keys() const;

  /// Converts this node. Supported T: double, float (finite), int, unsigned, std::int64_t,
  /// std::uint64_t (integers written without fraction, range-checked), bool (true/false only),
  /// std::string (any scalar), std::vector<double|int|std::string>, Eigen::Vector2d/3d/4d and
  /// Eigen::Matrix3d (3 rows of 3 numbers, or 9 numbers row-major). Instantiated in the .cpp
  /// only: any other T fails to link. @throws ConfigError naming what was expected and found.
  template <class T>
  T as() const;

  template <class T>
  T read_required(const std::string& key) const {
    return child(key).as<T>();
  }
  /// Absent key: returns false and leaves *out untouched. Present (even if null): converts.
  template <class T>
  bool read_optional(const std::string& key, T* out) const {
    if (!has(key)) {
      return false;
    }
    *out = child(key).as<T>();
    return true;
  }

  /// A number that must lie in [lo, hi] (a plausibility range; `unit` is named in the message).
  /// @throws ConfigError at the key: missing, not a finite number, or "must be in [lo, hi] unit".
  double read_in_range(const std::string& key, double lo, double hi, const std::string& unit) const;
  /// As read_in_range, for an optional key: absent returns false and leaves *out untouched.
  bool read_optional_in_range(const std::string& key, double* out, double lo, double hi,
                              const std::string& unit) const;

  /// @throws ConfigError at the first key not in `known` (at that key's own line), or at this
  /// node if it is not a map.
  void reject_unknown_keys(std::initializer_list<std::string_view> known) const;
  void reject_unknown_keys(const std::vector<std::string_view>& known) const;
  /// @throws ConfigError with path "<this>.key" unless `condition`; located at child `key` if
  /// present, else at this node.
  void check(bool condition, const std::string& key, const std::string& reason) const;
  /// @throws ConfigError at this node.
  [[noreturn]] void fail(const std::string& reason) const;

 private:
  template <class T>
  struct Reader;  // one specialization per type supported by as<T>(), defined in the .cpp

  // Nodes of a merged tree that came from another text than file_, with that text's name.
  using Grafts = std::vector<std::pair<YAML::Node, std::string>>;

  ConfigNode(YAML::Node node, std::string file, std::string path, YAML::Mark mark);
  static ConfigNode parse(const std::string& text, const std::string& name);
  void check_tree() const;  // keys scalar and unique, no recursive alias, bounded depth and size
  ConfigNode derived(const YAML::Node& node, std::string path, YAML::Mark mark) const;
  const std::string& file_of(const YAML::Node& node) const;

  const YAML::Node node_;
  std::string file_;
  std::string path_;
  int line_;
  int column_;
  std::shared_ptr<const Grafts> grafts_;
};

}  // namespace mavstack::config
