// A well-formed plugin: one layout, 'test_tri', three rotors at 90, 210 and 330 deg.
#include <memory>

#include "mavstack/allocation/geometry_registry.hpp"

namespace {

std::unique_ptr<mavstack::allocation::Geometry> make_test_tri(
    const mavstack::allocation::GeometryParams& /*params*/) {
  return std::make_unique<mavstack::allocation::RotorListGeometry>(
      "test_tri", mavstack::allocation::ring_of_rotors(3, 90.0, +1));
}

void register_test_geometries(mavstack::allocation::GeometryRegistry& registry) {
  registry.add("test_tri", &make_test_tri);
}

}  // namespace

MAVSTACK_GEOMETRY_PLUGIN(register_test_geometries)
