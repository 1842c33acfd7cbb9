#pragma once
// World: the fixed surroundings of a run, part of the model (MJCF's worldbody): the ground, and the
// obstacles a scene places (walls for the window cleaner, blocks for the ground-effect project). sim/
// reads them (initial-pose checks today; contact and ground effect as force elements next) and render/
// draws the same list, so the vehicle collides with what is drawn.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorlab {

struct Obstacle {
  enum class Shape { kBox, kMesh };
  Shape shape = Shape::kBox;
  std::string mesh_file;  // kMesh: absolute path; a mesh is drawn only (it has no collision shape)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // box centre / mesh origin, world frame
  Eigen::Vector3d size_m{1.0, 1.0, 1.0};                 // box extents along its own axes
  Eigen::Vector3d roll_pitch_yaw_rad = Eigen::Vector3d::Zero();  // ZYX, body -> world
  Eigen::Vector3d color_rgb{0.7, 0.7, 0.7};
  double friction = 0.5;  // Coulomb coefficient for contact
  std::string where;      // "FILE:LINE: field 'world.objects[i]'" for messages

  // Distance [m] from a world point to the box's surface: negative inside (the depth), 0 on it.
  // Meshes have no collision shape: +infinity.
  double signed_distance_m(const Eigen::Vector3d& point_world_m) const;
};

struct Ground {
  bool enabled = true;
  double height_m = 0.0;  // the plane z = height_m; the renderer's ground is at z = 0 too
};

struct World {
  Ground ground;
  std::vector<Obstacle> obstacles;
};

}  // namespace rotorlab
