#include "mavstack/allocation/geometry_registry.hpp"

#include <string>

#include <gtest/gtest.h>

#include "test/test_support.hpp"

namespace mavstack::allocation {
namespace {

using config::ConfigError;
using test::builtin_registry;
using test::setup_from;
using test::vehicle_yaml;

std::string error_of(const std::string& yaml, GeometryRegistry* registry) {
  try {
    setup_from(yaml, registry);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no ConfigError thrown>";
}

std::string error_of(const std::string& yaml) {
  GeometryRegistry registry = builtin_registry();
  return error_of(yaml, &registry);
}

// The built-ins are registered by one explicit function, in its documented order.
TEST(GeometryRegistry, BuiltinsInOrder) {
  EXPECT_EQ(builtin_registry().names(),
            (std::vector<std::string>{"hexa_x", "hexa_plus", "quad_x", "quad_plus", "octo_x", "generic"}));
}

// An unknown name is reported at its value, listing the known names.
TEST(GeometryRegistry, UnknownNameListsKnownOnes) {
  EXPECT_EQ(error_of(vehicle_yaml("  geometry: hexa_y\n")),
            "v.yaml:13:13: allocation.geometry: unknown geometry 'hexa_y' (known: hexa_x, "
            "hexa_plus, quad_x, quad_plus, octo_x, generic)");
}

// A name is registered once; a second registration is a programming error.
TEST(GeometryRegistry, RejectsDuplicateAndMalformedNames) {
  GeometryRegistry registry = builtin_registry();
  EXPECT_THROW(registry.add("hexa_x", nullptr), std::invalid_argument);
  EXPECT_THROW(registry.add("hexa-x", nullptr), std::invalid_argument);
}

// Built-in layouts take no params: a params map is a mistake reported at its key.
TEST(GeometryRegistry, BuiltinRejectsParams) {
  EXPECT_EQ(error_of(vehicle_yaml("  geometry: quad_x\n  params: {arms: 4}\n")),
            "v.yaml:14:11: allocation.params: geometry 'quad_x' takes no params");
}

// 'generic' without rotors fails in the vehicle loader, at the allocation map.
TEST(GeometryRegistry, GenericWithoutRotors) {
  EXPECT_EQ(error_of(vehicle_yaml("  geometry: generic\n")),
            "v.yaml:13:3: allocation.rotors: geometry 'generic' needs a list of rotors");
}

// failed_rotors must name rotors the layout has.
TEST(GeometryRegistry, FailedRotorOutOfRange) {
  EXPECT_EQ(error_of(vehicle_yaml("  geometry: quad_x\n  failed_rotors: [5]\n")),
            "v.yaml:14:18: allocation.failed_rotors: rotor 5 does not exist: 'quad_x' has rotors 1 "
            "to 4");
  GeometryRegistry registry = builtin_registry();
  const auto setup = setup_from(vehicle_yaml("  geometry: hexa_x\n  failed_rotors: [2, 6]\n"), &registry);
  EXPECT_EQ(setup.failed_rotors, (std::vector<bool>{false, true, false, false, false, true}));
}

// A library that cannot be opened: the error names the file and dlerror()'s reason.
TEST(GeometryPlugins, MissingLibraryNamesFileAndReason) {
  const std::string error =
      error_of(vehicle_yaml("  geometry: y6\n  library: /nonexistent/libgeo.so\n"));
  EXPECT_EQ(error.rfind("v.yaml:14:12: allocation.library: cannot load geometry library "
                        "'/nonexistent/libgeo.so': ", 0), 0U) << error;
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
}

// A relative library path is taken relative to the vehicle file's folder.
TEST(GeometryPlugins, RelativePathIsRelativeToTheFile) {
  GeometryRegistry registry = builtin_registry();
  try {
    load_allocation_setup(config::ConfigNode::load_string(
                              vehicle_yaml("  geometry: y6\n  library: libgeo.so\n"), "/some/dir/v.yaml"),
                          &registry);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'/some/dir/libgeo.so'"), std::string::npos) << e.what();
  }
}

// A shared library without the entry point is refused, naming the symbol.
TEST(GeometryPlugins, MissingEntryPoint) {
  const std::string error = error_of(vehicle_yaml(std::string("  geometry: y6\n  library: ") +
                                                  NO_SYMBOL_PLUGIN + "\n"));
  EXPECT_NE(error.find("v.yaml:14:12: allocation.library: geometry library '"), std::string::npos)
      << error;
  EXPECT_NE(error.find("' does not export mavstack_register_geometries: "), std::string::npos)
      << error;
}

// A plugin built for another ABI version is refused at load time, naming both versions.
TEST(GeometryPlugins, AbiMismatchNamesBothVersions) {
  GeometryRegistry registry = builtin_registry();
  const std::string error = error_of(
      vehicle_yaml(std::string("  geometry: y6\n  library: ") + BAD_ABI_PLUGIN + "\n"), &registry);
  const std::string expected = "was built for geometry ABI version " +
                               std::to_string(kGeometryAbiVersion + 1) +
                               ", this program has version " + std::to_string(kGeometryAbiVersion);
  EXPECT_NE(error.find(expected), std::string::npos) << error;
  EXPECT_EQ(registry.names().size(), 6U);  // nothing registered
}

// A good plugin adds its layout, which the vehicle file then selects by name; loading the same
// library again (a second vehicle) is harmless.
TEST(GeometryPlugins, LoadsAndCreatesPluginGeometry) {
  GeometryRegistry registry = builtin_registry();
  const std::string yaml = vehicle_yaml(std::string("  geometry: test_tri\n  library: ") + TEST_PLUGIN + "\n");
  const auto setup = setup_from(yaml, &registry);
  EXPECT_EQ(setup.geometry->name(), "test_tri");
  EXPECT_EQ(setup.geometry->rotor_count(), 3);
  EXPECT_NO_THROW(setup_from(yaml, &registry));
  EXPECT_TRUE(registry.contains("test_tri"));
}

}  // namespace
}  // namespace mavstack::allocation
