#include "geometries/hexa_plus.hpp"

#include "geometries/builtin_params.hpp"

namespace mavstack::allocation {

std::unique_ptr<Geometry> make_hexa_plus(const GeometryParams& params) {
  reject_params(params, "hexa_plus");
  return std::make_unique<RotorListGeometry>("hexa_plus", ring_of_rotors(6, 0, +1));
}

}  // namespace mavstack::allocation
