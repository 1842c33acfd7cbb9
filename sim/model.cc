#include "sim/model.h"

#include <utility>

namespace rotorlab {

Model::Model(const Airframe& airframe, World world)
    : rotors_(airframe.rotors),
      motor_time_constant_s_(airframe.motor_time_constant_s),
      gravity_m_s2_(airframe.gravity_m_s2),
      world_(std::move(world)),
      layout_(0, static_cast<Eigen::Index>(airframe.rotors.size())),
      mixer_matrix_(rotorlab::mixer_matrix(airframe.rotors)) {  // validates the rotor count first
  Body base;
  base.name = airframe.name.empty() ? "base" : airframe.name;
  base.mass_kg = airframe.mass_kg;
  base.inertia_kg_m2 = airframe.inertia_kg_m2;
  bodies_.push_back(base);
}

}  // namespace rotorlab
