#include "mavstack/common/plugin_library.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace mavstack::plugins {
namespace {
std::string dl_error() {
  const char* text = dlerror();
  return text != nullptr ? text : "unknown dlerror";
}
}  // namespace

std::string library_key(const std::string& path) {
  std::error_code error;
  const std::string canonical = std::filesystem::weakly_canonical(path, error).string();
  return error ? path : canonical;
}

void load_library(const std::string& path, const std::string& kind, const char* symbol, int abi,
                  const std::function<int(void* entry_point)>& call) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw std::runtime_error("cannot load " + kind + " library '" + path + "': " + dl_error());
  dlerror();
  void* entry = dlsym(handle, symbol);
  if (entry == nullptr) {
    const std::string reason = dl_error();
    dlclose(handle);  // nothing of it is in use yet
    throw std::runtime_error(kind + " library '" + path + "' does not export " + symbol + ": " + reason);
  }
  int plugin_abi = 0;
  try {
    plugin_abi = call(entry);
  } catch (const std::exception& e) {
    throw std::runtime_error(kind + " library '" + path + "': " + e.what());
  }
  if (plugin_abi != abi) {
    dlclose(handle);
    throw std::runtime_error(kind + " library '" + path + "' was built for " + kind + " ABI version " +
                             std::to_string(plugin_abi) + ", this program has version " + std::to_string(abi));
  }
}
}  // namespace mavstack::plugins
