#include <algorithm>
#include <stdexcept>

#include "mavstack/common/plugin_library.hpp"
#include "mavstack/runtime/component.hpp"

namespace mavstack::runtime {
void ComponentRegistry::add_entry(Entry entry) {
  if (find(entry.type) != nullptr) throw std::logic_error("component type '" + entry.type + "' registered twice");
  entries_.push_back(std::move(entry));
}

const ComponentRegistry::Entry* ComponentRegistry::find(std::string_view type) const {
  for (const Entry& e : entries_) {
    if (e.type == type) return &e;
  }
  return nullptr;
}

std::vector<std::string> ComponentRegistry::types() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.type);
  return out;
}

// The plugin links the SDK's shared libraries, so it shares the host's copy of them (one DDS runtime, one log).
void ComponentRegistry::load_library(const std::string& path) {
  const std::string key = plugins::library_key(path);
  if (std::find(libraries_.begin(), libraries_.end(), key) != libraries_.end()) return;
  // A mismatching plugin registers nothing (see MAVSTACK_COMPONENT_PLUGIN); a throwing one may have
  // registered some types, none of which are kept.
  ComponentRegistry staged = *this;
  plugins::load_library(path, "component", kRegisterComponentsSymbol, kComponentAbiVersion, [&](void* entry) {
    return reinterpret_cast<RegisterComponentsFunction>(entry)(&staged, kComponentAbiVersion);
  });
  staged.libraries_.push_back(key);
  *this = std::move(staged);  // all or nothing: a throwing plugin leaves the registry unchanged
}
}  // namespace mavstack::runtime
