#pragma once
// The scene layer's reader for the `arm:` section (sim/model/arm.h): mount, links (joint, mass, CoM, inertia,
// offset, mesh), the arm controller, the joint references and the payload, validated with file:line messages.
#include <Eigen/Core>
#include <string>

#include "core/yaml/yaml_fields.h"
#include "sim/model/airframe.h"
#include "sim/model/arm.h"

namespace rotorlab {

struct SimulationConfig;

// The root's `arm` section; an empty ArmConfig (no links) when the scene has none. `simulation` bounds
// the payload's pickup time.
ArmConfig read_arm(const YamlSection& root, const Airframe& airframe, const SimulationConfig& simulation,
                   const std::string& scene_dir);

// An inertia tensor under `key` of s ([Ixx, Iyy, Izz] or a 3x3 list of lists), or `fallback` if absent.
// Throws InputError (file:line) unless symmetric positive definite with each principal moment at most the
// sum of the other two (a rigid body's triangle inequality). The airframe (scene.cc) and arm links use it.
Eigen::Matrix3d read_inertia_tensor(const YamlSection& s, const std::string& key, const Eigen::Matrix3d& fallback);

}  // namespace rotorlab
