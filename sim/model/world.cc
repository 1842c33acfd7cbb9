#include "sim/model/world.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rotations.h"

namespace rotorlab {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Distance from a point (box frame) to an axis-aligned box of half extents h (Quilez's box SDF), and the
// outward normal at the closest point: outside, along the offset to the clamped point; inside, along the
// axis whose face is nearest.
double box_distance(const Eigen::Vector3d& local, const Eigen::Vector3d& h, Eigen::Vector3d& normal_local) {
  const Eigen::Vector3d d = local.cwiseAbs() - h;
  if (d.maxCoeff() > 0.0) {
    const Eigen::Vector3d offset = local - local.cwiseMax(-h).cwiseMin(h);
    const double distance = offset.norm();
    normal_local = offset / distance;
    return distance;
  }
  Eigen::Index axis = 0;
  const double depth = d.maxCoeff(&axis);
  normal_local = Eigen::Vector3d::Zero();
  normal_local[axis] = local[axis] >= 0.0 ? 1.0 : -1.0;
  return depth;
}

}  // namespace

double Obstacle::signed_distance_m(const Eigen::Vector3d& point_world_m) const {
  if (shape == WorldShape::kMesh) return kInfinity;
  const Eigen::Quaterniond q = quaternion_from_roll_pitch_yaw(roll_pitch_yaw_rad);
  const Eigen::Vector3d local = q.conjugate() * (point_world_m - position_m);
  if (shape == WorldShape::kPlane) return local.z();
  Eigen::Vector3d unused;
  return box_distance(local, 0.5 * size_m, unused);
}

double Surface::closest(const Eigen::Vector3d& point_world_m, Eigen::Vector3d& normal_world) const {
  if (shape == WorldShape::kPlane) {  // the height over the plane: only the local z is needed
    normal_world = world_from_local.col(2);
    return normal_world.dot(point_world_m - position_m);
  }
  const Eigen::Vector3d local = world_from_local.transpose() * (point_world_m - position_m);
  Eigen::Vector3d normal_local;
  const double distance = box_distance(local, half_size_m, normal_local);
  normal_world = world_from_local * normal_local;
  return distance;
}

double Surface::ray_distance_m(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir) const {
  const Eigen::Vector3d o = world_from_local.transpose() * (origin_m - position_m);
  const Eigen::Vector3d d = world_from_local.transpose() * dir;
  if (shape == WorldShape::kPlane) {
    if (o.z() <= 0.0 || d.z() >= 0.0) return kInfinity;  // behind the plane, or flying away from it
    return -o.z() / d.z();
  }
  // Slab method: the ray is inside the box between the largest entry and the smallest exit parameter.
  double enter = -kInfinity, leave = kInfinity;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > half_size_m[i]) return kInfinity;
      continue;
    }
    const double a = (-half_size_m[i] - o[i]) / d[i], b = (half_size_m[i] - o[i]) / d[i];
    enter = std::max(enter, std::min(a, b));
    leave = std::min(leave, std::max(a, b));
  }
  if (enter > leave || enter < 0.0) return kInfinity;
  return enter;
}

std::vector<Surface> collision_surfaces(const World& world) {
  std::vector<Surface> surfaces;
  if (world.ground.enabled) {
    Surface g;
    g.position_m = Eigen::Vector3d(0.0, 0.0, world.ground.height_m);
    g.friction = world.ground.friction;
    g.friction_static = world.ground.friction_static;
    g.name = "ground";
    surfaces.push_back(g);
  }
  for (size_t i = 0; i < world.obstacles.size(); ++i) {
    const Obstacle& o = world.obstacles[i];
    if (o.shape == WorldShape::kMesh) continue;
    Surface s;
    s.shape = o.shape;
    s.position_m = o.position_m;
    s.world_from_local = quaternion_from_roll_pitch_yaw(o.roll_pitch_yaw_rad).toRotationMatrix();
    s.half_size_m = 0.5 * o.size_m;
    s.friction = o.friction;
    s.friction_static = o.friction_static;
    s.name = "world.objects[" + std::to_string(i) + "]";
    surfaces.push_back(s);
  }
  return surfaces;
}

}  // namespace rotorlab
