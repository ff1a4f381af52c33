#pragma once
// Loading a plugin library (geometries, components): one way to open it, find its entry point, check its
// ABI version and say what went wrong.
#include <functional>
#include <string>

namespace mavstack::plugins {
/// The key under which a library counts as loaded once: its canonical path (the path if that fails).
std::string library_key(const std::string& path);

/// Opens `path` (RTLD_NOW | RTLD_LOCAL: one plugin's symbols do not resolve another's; all of them use the
/// host's shared SDK libraries) and calls `call` with its exported `symbol`. `call` registers into a staged
/// registry and returns the ABI version the plugin was built for. Errors name the `kind` of library:
/// @throws std::runtime_error if it does not load, lacks `symbol` (then it is closed again), throws during
/// registration (then it stays loaded: what it registered holds its code), or was built for an ABI version
/// other than `abi` (it registers nothing then, and is closed).
void load_library(const std::string& path, const std::string& kind, const char* symbol, int abi,
                  const std::function<int(void* entry_point)>& call);
}  // namespace mavstack::plugins
