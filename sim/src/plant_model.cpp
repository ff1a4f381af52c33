#include "mavstack/sim/plant_model.hpp"

namespace mavstack::sim {

PlantModel make_plant_model(const vehicle::VehicleDescription& description,
                            const std::vector<vehicle::RotorDescription>& rotors) {
  PlantModel model;
  model.mass_kg = description.mass_kg;
  model.inertia_kgm2 = description.inertia_kgm2;
  model.gravity_m_s2 = description.gravity_m_s2;
  for (const vehicle::RotorDescription& rotor : rotors) {
    model.rotors.push_back({rotor.position_B, rotor.spin, description.rotor_force_constant,
                            rotor.moment_constant.value_or(description.rotor_moment_constant)});
  }
  model.rotor_speed_min_rad_s = description.rotor_speed_min_rad_s;
  model.rotor_speed_max_rad_s = description.rotor_speed_max_rad_s;
  model.motor_time_constant_up_s = description.motor_time_constant_up_s;
  model.motor_time_constant_down_s = description.motor_time_constant_down_s;
  model.rotor_speed_unit_rad_s = description.rotor_speed_unit_rad_s;
  return model;
}

}  // namespace mavstack::sim
