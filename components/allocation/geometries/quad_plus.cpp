#include "geometries/quad_plus.hpp"

#include "geometries/builtin_params.hpp"

namespace mavstack::allocation {

std::unique_ptr<Geometry> make_quad_plus(const GeometryParams& params) {
  reject_params(params, "quad_plus");
  return std::make_unique<RotorListGeometry>("quad_plus", ring_of_rotors(4, 0, +1));
}

}  // namespace mavstack::allocation
