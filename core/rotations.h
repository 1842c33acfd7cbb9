#pragma once
// ZYX Euler angles [roll, pitch, yaw] of a body -> world rotation, and back: one convention for the
// simulator, the trajectory files and the renderer.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rotorlab {

Eigen::Vector3d roll_pitch_yaw(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternion_from_roll_pitch_yaw(const Eigen::Vector3d& rpy_rad);

}  // namespace rotorlab
