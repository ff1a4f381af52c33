#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mavstack/allocation/geometry.hpp"

namespace mavstack::allocation {

/// Version of everything a geometry plugin shares with the host: Geometry, Rotor,
/// GeometryParams, GeometryRegistry, vehicle::VehicleDescription and config::ConfigNode.
/// Bump it whenever one of their layouts or virtual tables changes.
inline constexpr int kGeometryAbiVersion = 1;

class GeometryRegistry;

/// Entry point a plugin library exports (use MAVSTACK_GEOMETRY_PLUGIN): registers its
/// geometries only if `host_abi_version` equals the plugin's kGeometryAbiVersion, and always
/// returns the plugin's kGeometryAbiVersion so that the host can name both on a mismatch.
extern "C" {
using RegisterGeometriesFunction = int (*)(GeometryRegistry* registry, int host_abi_version);
}
inline constexpr const char* kRegisterGeometriesSymbol = "mavstack_register_geometries";

/// Geometry factories by name: the built-ins (register_builtin_geometries) plus those of the
/// plugin libraries loaded at start-up. Not thread-safe; filled before any allocator exists.
class GeometryRegistry {
 public:
  /// @throws std::invalid_argument if `name` is not an identifier or already registered.
  void add(std::string name, GeometryFactory factory);
  bool contains(std::string_view name) const;
  std::vector<std::string> names() const;  // in registration order

  /// The layout params.vehicle.geometry names. @throws config::ConfigError at
  /// allocation.geometry listing the known names if it is unknown; whatever the factory throws.
  std::unique_ptr<Geometry> create(const GeometryParams& params) const;

  /// dlopen()s `path` and calls its kRegisterGeometriesSymbol. A library already loaded into this
  /// registry (same canonical path) is skipped. It is never unloaded: the geometries it creates
  /// run its code. @throws std::runtime_error naming the file and dlerror(), the missing
  /// symbol, or both ABI versions; nothing is registered then.
  void load_library(const std::string& path);

 private:
  std::vector<std::pair<std::string, GeometryFactory>> factories_;
  std::vector<std::string> libraries_;  // canonical paths already loaded
};

/// hexa_x, hexa_plus, quad_x, quad_plus, octo_x and generic, in that order.
void register_builtin_geometries(GeometryRegistry& registry);

/// The registry of this process, with the built-ins: allocator and simulator nodes share it, so a
/// plugin library is loaded once however many components name it. Start-up only (not thread-safe).
GeometryRegistry& process_geometry_registry();

}  // namespace mavstack::allocation

/// Defines the plugin entry point; `register_function` is `void f(GeometryRegistry&)`.
#define MAVSTACK_GEOMETRY_PLUGIN(register_function)                                         \
  extern "C" __attribute__((visibility("default"))) int mavstack_register_geometries(       \
      ::mavstack::allocation::GeometryRegistry* registry, int host_abi_version) {           \
    if (host_abi_version == ::mavstack::allocation::kGeometryAbiVersion) {                  \
      register_function(*registry);                                                          \
    }                                                                                        \
    return ::mavstack::allocation::kGeometryAbiVersion;                                     \
  }
