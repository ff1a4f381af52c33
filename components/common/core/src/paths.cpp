#include "mavstack/common/paths.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

// The install layout relative to itself (from GNUInstallDirs, set in CMake): the same in the build tree.
#ifndef MAVSTACK_LIBDIR_TO_DATADIR
#error "MAVSTACK_LIBDIR_TO_DATADIR must be defined (components/common/core/CMakeLists.txt)"
#endif
#ifndef MAVSTACK_BINDIR_TO_DATADIR
#error "MAVSTACK_BINDIR_TO_DATADIR must be defined (components/common/core/CMakeLists.txt)"
#endif

namespace mavstack::paths {
namespace {
namespace fs = std::filesystem;

// Any address inside this library: dladdr() names the file it was loaded from.
const char kAnchor = 0;

fs::path library_dir() {
  Dl_info info{};
  if (dladdr(&kAnchor, &info) == 0 || info.dli_fname == nullptr || *info.dli_fname == '\0') return {};
  return fs::path(info.dli_fname).parent_path();
}

fs::path executable_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

bool is_dir(const fs::path& p) {
  std::error_code error;
  return !p.empty() && fs::is_directory(p, error);
}
}  // namespace

std::string data_dir() {
  if (const char* env = std::getenv("MAVSTACK_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!is_dir(env)) throw std::runtime_error(std::string("MAVSTACK_DATA_DIR: '") + env + "' is not a folder");
    return env;
  }
  // The base without links, so that dropping its '..' lexically is right: <prefix>/share/mavstack, not
  // <prefix>/lib/../share/mavstack, in messages and in the paths resolved against it.
  std::string tried;
  const std::pair<fs::path, const char*> bases[] = {{library_dir(), MAVSTACK_LIBDIR_TO_DATADIR},
                                                    {executable_dir(), MAVSTACK_BINDIR_TO_DATADIR}};
  for (const auto& [base, to_data] : bases) {
    if (base.empty()) continue;
    std::error_code error;
    const fs::path real_base = fs::weakly_canonical(base, error);
    const fs::path candidate = ((error ? base : real_base) / to_data).lexically_normal();
    if (is_dir(candidate)) return candidate.string();
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw std::runtime_error("mavstack data folder not found (tried " + (tried.empty() ? "nothing" : tried) +
                           "); set MAVSTACK_DATA_DIR to the installed share/mavstack or the source deploy/");
}

std::string data_file(const std::string& relative) { return (fs::path(data_dir()) / relative).string(); }

std::vector<std::string> plugin_search_path() {
  std::vector<std::string> dirs;
  const char* env = std::getenv("MAVSTACK_PLUGIN_PATH");
  if (env == nullptr) return dirs;
  const std::string text = env;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t colon = std::min(text.find(':', start), text.size());
    if (colon > start) dirs.push_back(text.substr(start, colon - start));
    start = colon + 1;
  }
  return dirs;
}

std::string resolve_plugin(const std::string& name, const std::string& base_dir) {
  const fs::path path(name);
  if (path.is_absolute()) return name;
  if (name.find('/') == std::string::npos) {
    for (const std::string& dir : plugin_search_path()) {
      std::error_code error;
      const fs::path candidate = fs::path(dir) / name;
      if (fs::is_regular_file(candidate, error)) return candidate.string();
    }
  }
  return (fs::path(base_dir) / path).lexically_normal().string();
}
}  // namespace mavstack::paths
