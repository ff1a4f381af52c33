#include "geometries/octo_x.hpp"

#include "geometries/builtin_params.hpp"

namespace mavstack::allocation {

std::unique_ptr<Geometry> make_octo_x(const GeometryParams& params) {
  reject_params(params, "octo_x");
  return std::make_unique<RotorListGeometry>("octo_x", ring_of_rotors(8, 22.5, +1));
}

}  // namespace mavstack::allocation
