#include "geometries/generic.hpp"

#include "geometries/builtin_params.hpp"
#include "mavstack/vehicle/vehicle_description.hpp"

namespace mavstack::allocation {

std::unique_ptr<Geometry> make_generic(const GeometryParams& params) {
  reject_params(params, "generic");
  const vehicle::VehicleDescription& vehicle = params.vehicle;
  // The vehicle loader already insists on a list; this guards descriptions built in code.
  params.allocation.check(!vehicle.rotors.empty(), "rotors",
                          "geometry 'generic' needs a list of rotors");
  std::vector<Rotor> rotors;
  for (const vehicle::RotorDescription& r : vehicle.rotors) {
    const double moment_factor =
        r.moment_constant ? *r.moment_constant / vehicle.rotor_moment_constant : 1.0;
    rotors.push_back({r.position_B / vehicle.arm_length_m, r.spin, moment_factor});
  }
  return std::make_unique<RotorListGeometry>("generic", std::move(rotors));
}

}  // namespace mavstack::allocation
