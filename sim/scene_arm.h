#pragma once
// The scene layer's reader for the `arm:` section (sim/arm.h): mount, links (joint, mass, CoM, inertia,
// offset, mesh), the arm controller and the joint references, validated with file:line messages.
#include <string>

#include "sim/airframe.h"
#include "sim/arm.h"
#include "sim/yaml_fields.h"

namespace rotorlab {

// The root's `arm` section; an empty ArmConfig (no links) when the scene has none.
ArmConfig read_arm(const YamlSection& root, const Airframe& airframe, const std::string& scene_dir);

}  // namespace rotorlab
