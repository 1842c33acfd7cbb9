// The force element kinds a scene can turn on: one overload each, with the kind's place in the sum of
// forces (ground effect scales the rotors' thrust before contact and aerodynamics add theirs).
#include <memory>

#include "sim/forces/aerodynamics.h"
#include "sim/forces/contact.h"
#include "sim/forces/ground_effect.h"
#include "sim/spec/force_element_spec.h"
#include "sim/spec/scene.h"

namespace rotorlab {

ForceElementSpec force_element_spec(const GroundEffectConfig& config) {
  return {"ground_effect", 0, config, [](const Scene& s, const std::any& c) -> std::shared_ptr<ForceElement> {
            return std::make_shared<GroundEffect>(std::any_cast<const GroundEffectConfig&>(c), s.world, s.airframe.rotors);
          }};
}

ForceElementSpec force_element_spec(const ContactConfig& config) {
  return {"contact", 1, config, [](const Scene& s, const std::any& c) -> std::shared_ptr<ForceElement> {
            return std::make_shared<Contact>(std::any_cast<const ContactConfig&>(c), s.world, s.airframe.mass_kg);
          }};
}

ForceElementSpec force_element_spec(const AerodynamicsConfig& config) {
  return {"aerodynamics", 2, config, [](const Scene& s, const std::any& c) -> std::shared_ptr<ForceElement> {
            return std::make_shared<Aerodynamics>(std::any_cast<const AerodynamicsConfig&>(c), s.wind,
                                                  s.simulation.dynamics_step_s);
          }};
}

}  // namespace rotorlab
