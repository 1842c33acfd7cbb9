#include "sim/world.h"

#include <Eigen/Geometry>
#include <limits>

#include "sim/rigid_body.h"

namespace rotorlab {

double Obstacle::signed_distance_m(const Eigen::Vector3d& point_world_m) const {
  if (shape != Shape::kBox) return std::numeric_limits<double>::infinity();
  // In the box's frame the distance is that of an axis-aligned box (Quilez's box SDF).
  const Eigen::Quaterniond q = quaternion_from_roll_pitch_yaw(roll_pitch_yaw_rad);
  const Eigen::Vector3d local = q.conjugate() * (point_world_m - position_m);
  const Eigen::Vector3d d = local.cwiseAbs() - 0.5 * size_m;
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

}  // namespace rotorlab
