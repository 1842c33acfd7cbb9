#pragma once
// The scene layer's readers for the world and for the fields render/ shares with it (mesh files,
// rotations, colours), so each is parsed and checked in one place.
#include <Eigen/Core>
#include <string>

#include "core/yaml/yaml_fields.h"
#include "sim/model/world.h"

namespace rotorlab {

// `world: {objects: [...]}`, or the list `render.world` of scenes written before the world moved into the
// model (both at once is refused). Each object: {shape: box|mesh, mesh, position_m, size_m,
// roll_pitch_yaw | roll_pitch_yaw_deg, color, friction}.
World read_world(const YamlSection& root, const std::string& scene_dir);

// Field `mesh`: a file beside the scene or among the shipped meshes (core/data_dir.h); absolute path.
std::string read_mesh_file(const YamlSection& s, const std::string& scene_dir);
// roll_pitch_yaw [rad] or roll_pitch_yaw_deg (not both), ZYX; zero when absent.
Eigen::Vector3d read_rotation(const YamlSection& s);
// Field `color`: [r, g, b] in 0..1.
Eigen::Vector3d read_color(const YamlSection& s, const Eigen::Vector3d& fallback);

// Refuses (InputError naming both) an obstacle that overlaps a vehicle of `radius_m` at `position_m`.
void check_clear_of_obstacles(const World& world, const Eigen::Vector3d& position_m, double radius_m,
                              const std::string& initial_where);

}  // namespace rotorlab
