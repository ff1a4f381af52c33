#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "mavstack/runtime/component.hpp"

namespace mavstack::runtime {
namespace {
std::string dl_error() {
  const char* text = dlerror();
  return text != nullptr ? text : "unknown dlerror";
}
}  // namespace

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

// As GeometryRegistry::load_library (components/allocation/src/geometry_registry.cpp): the plugin links
// the SDK's shared libraries, so it shares the host's copy of them (one DDS runtime, one log).
void ComponentRegistry::load_library(const std::string& path) {
  std::error_code error;
  const std::string canonical = std::filesystem::weakly_canonical(path, error).string();
  const std::string key = error ? path : canonical;
  if (std::find(libraries_.begin(), libraries_.end(), key) != libraries_.end()) return;
  // RTLD_LOCAL: one plugin's symbols do not resolve another's.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw std::runtime_error("cannot load component library '" + path + "': " + dl_error());
  dlerror();
  void* symbol = dlsym(handle, kRegisterComponentsSymbol);
  if (symbol == nullptr) {
    const std::string reason = dl_error();
    dlclose(handle);  // nothing of it is in use yet
    throw std::runtime_error("component library '" + path + "' does not export " +
                             std::string(kRegisterComponentsSymbol) + ": " + reason);
  }
  const auto register_components = reinterpret_cast<RegisterComponentsFunction>(symbol);
  // A mismatching plugin registers nothing (see MAVSTACK_COMPONENT_PLUGIN), so it can be closed. A throwing
  // one may have registered some types: they hold its code, so it stays loaded, but none are kept.
  ComponentRegistry staged = *this;
  int plugin_abi = 0;
  try {
    plugin_abi = register_components(&staged, kComponentAbiVersion);
  } catch (const std::exception& e) {
    throw std::runtime_error("component library '" + path + "': " + e.what());
  }
  if (plugin_abi != kComponentAbiVersion) {
    dlclose(handle);
    throw std::runtime_error("component library '" + path + "' was built for component ABI version " +
                             std::to_string(plugin_abi) + ", this program has version " +
                             std::to_string(kComponentAbiVersion));
  }
  staged.libraries_.push_back(key);
  *this = std::move(staged);  // all or nothing: a throwing plugin leaves the registry unchanged
}
}  // namespace mavstack::runtime
