#include "core/rotations.h"

#include <algorithm>
#include <cmath>

namespace rotorlab {

Eigen::Vector3d roll_pitch_yaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  // R = Rz(yaw) Ry(pitch) Rx(roll): r20 = -sin(pitch), r21/r22 = tan(roll), r10/r00 = tan(yaw).
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw);
}

Eigen::Quaterniond quaternion_from_roll_pitch_yaw(const Eigen::Vector3d& rpy_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()));
}

}  // namespace rotorlab
