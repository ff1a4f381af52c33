#include <cstdlib>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mavstack/config/config_node.hpp"
#include "mavstack/runtime/component.hpp"
#include "mavstack/runtime/process.hpp"

namespace mavstack::runtime {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kProbeDir = PROBE_PLUGIN_DIR;
const std::string kProbeName = PROBE_PLUGIN_NAME;
const std::string kProbe = kProbeDir + "/" + kProbeName;

std::string load_error(ComponentRegistry* registry, const std::string& path) {
  try {
    registry->load_library(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "<nothing thrown>";
}

// A process file named as if it were in the probe plugin's folder (relative plugins resolve against it).
ProcessSpec process_with(const std::string& plugins, const ComponentRegistry& registry) {
  const std::string yaml = "process:\n  name: p\n  plugins: " + plugins + "\ncomponents:\n  - {name: a, type: plugin_probe}\n";
  return load_process_spec(config::ConfigNode::load_string(yaml, kProbeDir + "/proc.yaml"), registry);
}

std::string process_error(const std::string& plugins) {
  try {
    process_with(plugins, ComponentRegistry{});
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "<no ConfigError thrown>";
}

// A plugin's types join the registry; loading the same file again is skipped, not a second registration.
TEST(ComponentRegistry, LoadsPluginTypesOnce) {
  ComponentRegistry registry;
  registry.load_library(kProbe);
  ASSERT_NE(registry.find("plugin_probe"), nullptr);
  EXPECT_EQ(registry.find("plugin_probe")->description, "registry test type");
  registry.load_library(kProbe);
  EXPECT_EQ(registry.types(), std::vector<std::string>{"plugin_probe"});
}

// A plugin built for another ABI version is refused naming both versions; it registers nothing.
TEST(ComponentRegistry, RefusesOtherAbiVersionNamingBoth) {
  ComponentRegistry registry;
  EXPECT_EQ(load_error(&registry, BAD_ABI_PLUGIN),
            std::string("component library '") + BAD_ABI_PLUGIN + "' was built for component ABI version " +
                std::to_string(kComponentAbiVersion + 1) + ", this program has version " +
                std::to_string(kComponentAbiVersion));
  EXPECT_TRUE(registry.types().empty());
}

// A shared library without the entry point is refused naming the symbol.
TEST(ComponentRegistry, RefusesLibraryWithoutEntryPoint) {
  ComponentRegistry registry;
  EXPECT_THAT(load_error(&registry, NO_ENTRY_POINT_PLUGIN),
              StartsWith(std::string("component library '") + NO_ENTRY_POINT_PLUGIN +
                         "' does not export mavstack_register_components: "));
}

// A registration that throws half-way (a type twice) is reported with the file, and keeps none of its types.
TEST(ComponentRegistry, ThrowingRegistrationKeepsNothing) {
  ComponentRegistry registry;
  registry.load_library(kProbe);
  EXPECT_EQ(load_error(&registry, TWICE_PLUGIN),
            std::string("component library '") + TWICE_PLUGIN + "': component type 'twice_a' registered twice");
  EXPECT_EQ(registry.types(), std::vector<std::string>{"plugin_probe"});
}

// process.plugins: a relative path is relative to the process file, and the types are that file's only:
// the registry the caller gave is unchanged (another process file of a deployment has its own plugins).
TEST(ProcessPlugins, RelativeToTheFileAndOnlyForIt) {
  const ComponentRegistry registry;
  const ProcessSpec spec = process_with("[./" + kProbeName + "]", registry);
  ASSERT_EQ(spec.components.size(), 1u);
  EXPECT_EQ(spec.components[0].type, "plugin_probe");
  EXPECT_EQ(spec.plugins, std::vector<std::string>{kProbe});
  EXPECT_EQ(registry.find("plugin_probe"), nullptr);
}

// A bare file name is searched in the folders of MAVSTACK_PLUGIN_PATH (empty entries skipped).
TEST(ProcessPlugins, BareNameSearchedInPluginPath) {
  ASSERT_EQ(::setenv("MAVSTACK_PLUGIN_PATH", ("/nonexistent::" + kProbeDir).c_str(), 1), 0);
  const ProcessSpec spec = process_with("[" + kProbeName + "]", ComponentRegistry{});
  ::unsetenv("MAVSTACK_PLUGIN_PATH");
  EXPECT_EQ(spec.plugins, std::vector<std::string>{kProbe});
}

// A library that does not load is a config error at its entry, with the path dlopen() was given and why.
TEST(ProcessPlugins, MissingLibraryIsConfigErrorAtItsEntry) {
  ASSERT_EQ(::setenv("MAVSTACK_PLUGIN_PATH", "/nonexistent", 1), 0);
  const std::string error = process_error("[libnothere.so]");
  ::unsetenv("MAVSTACK_PLUGIN_PATH");
  EXPECT_THAT(error, StartsWith(kProbeDir + "/proc.yaml:3:13: process.plugins[0]: cannot load component library '" +
                                kProbeDir + "/libnothere.so': "));
  EXPECT_THAT(error, HasSubstr("No such file or directory"));
  EXPECT_THAT(error, HasSubstr("(nor in MAVSTACK_PLUGIN_PATH: /nonexistent)"));
}

// A library without the entry point is a config error at its entry, naming the symbol.
TEST(ProcessPlugins, NoEntryPointIsConfigErrorAtItsEntry) {
  const std::string column = std::to_string(13 + kProbe.size() + 2);  // "  plugins: [" is 12 characters
  EXPECT_THAT(process_error(std::string("[") + kProbe + ", " + NO_ENTRY_POINT_PLUGIN + "]"),
              StartsWith(kProbeDir + "/proc.yaml:3:" + column + ": process.plugins[1]: component library '" +
                         NO_ENTRY_POINT_PLUGIN + "' does not export mavstack_register_components"));
}

// An empty or non-list plugins key is refused at the key.
TEST(ProcessPlugins, RejectsEmptyList) {
  EXPECT_EQ(process_error("[]"),
            kProbeDir + "/proc.yaml:3:12: process.plugins: expected a non-empty list of component plugin libraries");
}

}  // namespace
}  // namespace mavstack::runtime
