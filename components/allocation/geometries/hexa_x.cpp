#include "geometries/hexa_x.hpp"

#include "geometries/builtin_params.hpp"

namespace mavstack::allocation {

std::unique_ptr<Geometry> make_hexa_x(const GeometryParams& params) {
  reject_params(params, "hexa_x");
  return std::make_unique<RotorListGeometry>("hexa_x", ring_of_rotors(6, 30, +1));
}

}  // namespace mavstack::allocation
