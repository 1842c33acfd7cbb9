#include "sim/run/scene_force_elements.h"

#include <memory>

#include "sim/forces/aerodynamics.h"
#include "sim/forces/arm_joint_forces.h"
#include "sim/forces/contact.h"
#include "sim/forces/ground_effect.h"

namespace rotorlab {

ForceElementList scene_force_elements(const Scene& scene) {
  ForceElementList elements;
  // Each element the scene turns on is appended here, in the order its forces are summed.
  if (scene.arm.present()) elements.push_back(std::make_shared<ArmJointForces>());
  if (scene.ground_effect.model != GroundEffectModel::kNone) {
    elements.push_back(std::make_shared<GroundEffect>(scene.ground_effect, scene.world, scene.airframe.rotors));
  }
  if (scene.contact.enabled) elements.push_back(std::make_shared<Contact>(scene.contact, scene.world, scene.airframe.mass_kg));
  if (scene.aerodynamics.enabled) {
    elements.push_back(std::make_shared<Aerodynamics>(scene.aerodynamics, scene.wind, scene.simulation.dynamics_step_s));
  }
  return elements;
}

}  // namespace rotorlab
