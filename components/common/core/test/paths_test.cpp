#include "mavstack/common/paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace mavstack::paths {
namespace {
namespace fs = std::filesystem;

// Sets an environment variable for one test and restores the old value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    had_ = std::getenv(name) != nullptr;
    value ? ::setenv(name, value, 1) : ::unsetenv(name);
  }
  ~ScopedEnv() { had_ ? ::setenv(name_, old_.c_str(), 1) : ::unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::string old_;
  bool had_{false};
};

// A fresh folder under the system's temporary folder, removed at the end.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "paths_test.XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Run from the build tree (no MAVSTACK_DATA_DIR), the data folder is build/share/mavstack beside the
// library's folder: the link to deploy/, so the shipped QoS profiles are there.
TEST(Paths, BuildTreeDataFolderHasTheQosProfiles) {
  const ScopedEnv env("MAVSTACK_DATA_DIR", nullptr);
  const std::string dir = data_dir();
  EXPECT_EQ(fs::path(dir).filename(), "mavstack");
  EXPECT_EQ(fs::path(dir).parent_path().filename(), "share");
  EXPECT_TRUE(fs::is_regular_file(data_file("qos/mavstack_profiles.xml"))) << dir;
}

// MAVSTACK_DATA_DIR comes first, and must be a folder.
TEST(Paths, EnvironmentComesFirstAndMustBeAFolder) {
  const TempDir tmp;
  {
    const ScopedEnv env("MAVSTACK_DATA_DIR", tmp.path().c_str());
    EXPECT_EQ(data_dir(), tmp.path().string());
    EXPECT_EQ(data_file("qos/x.xml"), (tmp.path() / "qos/x.xml").string());
  }
  const std::string missing = (tmp.path() / "nothing").string();
  const ScopedEnv env("MAVSTACK_DATA_DIR", missing.c_str());
  try {
    data_dir();
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "MAVSTACK_DATA_DIR: '" + missing + "' is not a folder");
  }
}

// An absolute path is kept; a bare name comes from the first MAVSTACK_PLUGIN_PATH folder that has it, else
// from beside the config file, as does any relative path with a folder in it.
TEST(Paths, PluginResolution) {
  const TempDir tmp;
  fs::create_directories(tmp.path() / "a");
  fs::create_directories(tmp.path() / "b");
  std::ofstream(tmp.path() / "b" / "libp.so") << "";
  const std::string search = (tmp.path() / "a").string() + "::" + (tmp.path() / "b").string();
  const ScopedEnv env("MAVSTACK_PLUGIN_PATH", search.c_str());
  EXPECT_EQ(plugin_search_path(), (std::vector<std::string>{(tmp.path() / "a").string(), (tmp.path() / "b").string()}));
  EXPECT_EQ(resolve_plugin("/opt/x/libp.so", "/etc/cfg"), "/opt/x/libp.so");
  EXPECT_EQ(resolve_plugin("libp.so", "/etc/cfg"), (tmp.path() / "b" / "libp.so").string());
  EXPECT_EQ(resolve_plugin("libq.so", "/etc/cfg"), "/etc/cfg/libq.so");
  EXPECT_EQ(resolve_plugin("./libp.so", "/etc/cfg"), "/etc/cfg/libp.so");
  EXPECT_EQ(resolve_plugin("../lib/libp.so", "/etc/cfg"), "/etc/lib/libp.so");
}
}  // namespace
}  // namespace mavstack::paths
