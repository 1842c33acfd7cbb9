#include "sim/run/scene_force_elements.h"

#include <memory>

#include "sim/forces/arm_joint_forces.h"

namespace rotorlab {

ForceElementList scene_force_elements(const Scene& scene) {
  ForceElementList elements;
  // Each element the scene turns on is appended here, in the order its forces are summed.
  if (scene.arm.present()) elements.push_back(std::make_shared<ArmJointForces>());
  for (const ForceElementSpec& e : scene.force_elements) elements.push_back(e.make(scene, e.config));
  return elements;
}

}  // namespace rotorlab
