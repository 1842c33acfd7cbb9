#include "sim/scene_force_elements.h"

#include <memory>

#include "sim/aerodynamics.h"

namespace rotorlab {

ForceElementList scene_force_elements(const Scene& scene) {
  ForceElementList elements;
  // Each element the scene turns on is appended here, in the order its forces are summed.
  if (scene.aerodynamics.enabled) {
    elements.push_back(std::make_shared<Aerodynamics>(scene.aerodynamics, scene.wind, scene.simulation.dynamics_step_s));
  }
  return elements;
}

}  // namespace rotorlab
