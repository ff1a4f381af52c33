#include "geometries/quad_x.hpp"

#include "geometries/builtin_params.hpp"

namespace mavstack::allocation {

std::unique_ptr<Geometry> make_quad_x(const GeometryParams& params) {
  reject_params(params, "quad_x");
  return std::make_unique<RotorListGeometry>("quad_x", ring_of_rotors(4, 45, +1));
}

}  // namespace mavstack::allocation
