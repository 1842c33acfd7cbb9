#pragma once
// The force elements a scene chooses (contact, ground effect, aerodynamics, wind, ...), after the rotors'
// own element, which the plant always has. One line per element kind in scene_force_elements.cc: an
// element reads its typed config from the Scene (parsed and validated at load by the scene layer).
#include "sim/forces/force_element.h"
#include "sim/spec/scene.h"

namespace rotorlab {

ForceElementList scene_force_elements(const Scene& scene);

}  // namespace rotorlab
