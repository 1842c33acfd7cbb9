#pragma once
// The scene loader: a YAML scene file -> the typed Scene (sim/spec/scene.h), one reader per section
// (sim/loader/scene_*.h) and per controller (controller_readers.h).
#include <string>

#include "sim/spec/scene.h"

namespace rotorlab {

// Reads and validates a scene file. Throws InputError ("FILE:LINE: field '...': ...") on bad input:
// unknown keys (with the closest valid name), wrong types, mass <= 0, inertia not positive definite,
// max rotor speed below hover speed, waypoint times not increasing, ...
Scene load_scene(const std::string& path);

}  // namespace rotorlab
