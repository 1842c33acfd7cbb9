#pragma once
// The force elements of a run, after the rotors' own element, which the plant always has: the arm's
// joint forces when the scene has an arm, then each of the scene's element specs
// (sim/spec/force_element_spec.h) made for the run, in the order their forces are summed.
#include "sim/forces/force_element.h"
#include "sim/spec/scene.h"

namespace rotorlab {

ForceElementList scene_force_elements(const Scene& scene);

}  // namespace rotorlab
