#pragma once
// World: the fixed surroundings of a run, part of the model (MJCF's worldbody): the ground, and the
// obstacles a scene places (walls for the window cleaner, blocks for the ground-effect project). sim/
// reads them (initial-pose checks today; contact and ground effect as force elements next) and render/
// draws the same list, so the vehicle collides with what is drawn.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rotorlab {

// The shapes of the world's objects, one list for the scene, the collision surfaces and the renderer:
//   kBox   a solid box (size_m along its own axes);
//   kPlane a wall or ceiling, the half-space behind the plane through position_m whose outward normal is
//          the object's +z axis (roll_pitch_yaw turns it); size_m only sizes the drawn slab;
//   kMesh  a mesh file, drawn only (it has no collision shape).
enum class WorldShape { kBox, kPlane, kMesh };
// Their names in scene files (`world.objects[i].shape`).
struct WorldShapeName {
  WorldShape shape;
  const char* name;
};
inline constexpr WorldShapeName kWorldShapes[] = {
    {WorldShape::kBox, "box"}, {WorldShape::kPlane, "plane"}, {WorldShape::kMesh, "mesh"}};

struct Obstacle {
  WorldShape shape = WorldShape::kBox;
  std::string mesh_file;  // kMesh: absolute path; a mesh is drawn only (it has no collision shape)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // box centre / mesh origin, world frame
  Eigen::Vector3d size_m{1.0, 1.0, 1.0};                 // box extents along its own axes
  Eigen::Vector3d roll_pitch_yaw_rad = Eigen::Vector3d::Zero();  // ZYX, body -> world
  Eigen::Vector3d color_rgb{0.7, 0.7, 0.7};
  double friction = 0.5;         // kinetic Coulomb coefficient for contact
  double friction_static = 0.5;  // static coefficient (>= kinetic)
  std::string where;      // "FILE:LINE: field 'world.objects[i]'" for messages

  // Distance [m] from a world point to the box's surface: negative inside (the depth), 0 on it.
  // Meshes have no collision shape: +infinity.
  double signed_distance_m(const Eigen::Vector3d& point_world_m) const;
};

struct Ground {
  bool enabled = true;
  double height_m = 0.0;  // the plane z = height_m
  double friction = 0.5;         // kinetic Coulomb coefficient
  double friction_static = 0.5;  // static coefficient (>= kinetic)
};

struct World {
  Ground ground;
  std::vector<Obstacle> obstacles;
};

// A surface the vehicle can touch or blow on: the ground, a plane or a box, with its pose precomputed
// so the hot path (contact, ground effect: every derivative call) turns no Euler angles.
struct Surface {
  WorldShape shape = WorldShape::kPlane;  // kPlane or kBox (meshes have no surface)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();     // a point of the plane / the box centre
  Eigen::Matrix3d world_from_local = Eigen::Matrix3d::Identity();  // plane: local +z is the outward normal
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Zero();    // box only
  double friction = 0.5;
  double friction_static = 0.5;
  std::string name;  // "ground", "world.objects[2]"

  // Signed distance [m] from a world point to the surface (negative inside) and the outward unit normal
  // at the closest surface point.
  double closest(const Eigen::Vector3d& point_world_m, Eigen::Vector3d& normal_world) const;
  // Distance [m] along the unit direction `dir` from `origin` to where the ray first enters the solid
  // (origin outside); +infinity when it misses or starts inside.
  double ray_distance_m(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir) const;
};

// The collision surfaces of a world, in a fixed order: the ground (when enabled), then every box and
// plane in list order (meshes are drawn only).
std::vector<Surface> collision_surfaces(const World& world);

}  // namespace rotorlab
