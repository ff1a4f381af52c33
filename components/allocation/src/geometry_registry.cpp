#include "mavstack/allocation/geometry_registry.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "geometries/generic.hpp"
#include "geometries/hexa_plus.hpp"
#include "geometries/hexa_x.hpp"
#include "geometries/octo_x.hpp"
#include "geometries/quad_plus.hpp"
#include "geometries/quad_x.hpp"
#include "mavstack/common/plugin_library.hpp"
#include "mavstack/config/config_node.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::allocation {
namespace {

bool is_identifier(const std::string& text) {
  if (text.empty() || std::isdigit(static_cast<unsigned char>(text[0])) != 0) {
    return false;
  }
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
}

}  // namespace

void GeometryRegistry::add(std::string name, GeometryFactory factory) {
  if (!is_identifier(name)) {
    throw std::invalid_argument("geometry name must be an identifier, got '" + name + "'");
  }
  if (contains(name)) {
    throw std::invalid_argument("geometry '" + name + "' is registered twice");
  }
  if (factory == nullptr) {
    throw std::invalid_argument("geometry '" + name + "' has no factory");
  }
  factories_.emplace_back(std::move(name), factory);
}

bool GeometryRegistry::contains(std::string_view name) const {
  return std::any_of(factories_.begin(), factories_.end(),
                     [&](const auto& entry) { return entry.first == name; });
}

std::vector<std::string> GeometryRegistry::names() const {
  std::vector<std::string> names;
  for (const auto& entry : factories_) {
    names.push_back(entry.first);
  }
  return names;
}

std::unique_ptr<Geometry> GeometryRegistry::create(const GeometryParams& params) const {
  const std::string& name = params.vehicle.geometry;
  for (const auto& [known, factory] : factories_) {
    if (known == name) {
      std::unique_ptr<Geometry> geometry = factory(params);
      const int count = geometry ? geometry->rotor_count() : 0;
      params.allocation.check(count >= 1 && count <= kMaxRotors, "geometry",
                              "geometry '" + name + "' has " + std::to_string(count) +
                                  " rotors; 1 to " + std::to_string(kMaxRotors) + " are supported");
      return geometry;
    }
  }
  std::string known_list;
  for (const auto& entry : factories_) {
    known_list += (known_list.empty() ? "" : ", ") + entry.first;
  }
  params.allocation.check(false, "geometry",
                          "unknown geometry '" + name + "' (known: " + known_list + ")");
  return nullptr;  // not reached: check(false, ...) throws
}

void GeometryRegistry::load_library(const std::string& path) {
  const std::string key = plugins::library_key(path);
  if (std::find(libraries_.begin(), libraries_.end(), key) != libraries_.end()) return;
  // A mismatching plugin registers nothing (see MAVSTACK_GEOMETRY_PLUGIN).
  GeometryRegistry staged = *this;
  plugins::load_library(path, "geometry", kRegisterGeometriesSymbol, kGeometryAbiVersion, [&](void* entry) {
    return reinterpret_cast<RegisterGeometriesFunction>(entry)(&staged, kGeometryAbiVersion);
  });
  staged.libraries_.push_back(key);
  *this = std::move(staged);  // all or nothing: a throwing plugin leaves the registry unchanged
}

void register_builtin_geometries(GeometryRegistry& registry) {
  registry.add("hexa_x", &make_hexa_x);        // Sec. III-C, rotor i at 30 + (i-1)*60 deg
  registry.add("hexa_plus", &make_hexa_plus);  // rotor i at (i-1)*60 deg
  registry.add("quad_x", &make_quad_x);        // rotor i at 45 + (i-1)*90 deg
  registry.add("quad_plus", &make_quad_plus);  // rotor i at (i-1)*90 deg
  registry.add("octo_x", &make_octo_x);        // rotor i at 22.5 + (i-1)*45 deg
  registry.add("generic", &make_generic);      // rotors listed in allocation.rotors
}

GeometryRegistry& process_geometry_registry() {
  static GeometryRegistry registry = [] {
    GeometryRegistry r;
    register_builtin_geometries(r);
    return r;
  }();
  return registry;
}

}  // namespace mavstack::allocation
