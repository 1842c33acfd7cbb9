#include "sim/rigid_body.h"

#include <algorithm>
#include <cmath>

namespace rotorlab {

RigidBodyVector pack(const RigidBodyState& s) {
  RigidBodyVector x;
  StateLayout::position(x) = s.position_m;
  StateLayout::velocity(x) = s.velocity_m_s;
  StateLayout::set_quaternion(x, s.attitude);
  StateLayout::body_rates(x) = s.body_rates_rad_s;
  return x;
}

RigidBodyState unpack(const RigidBodyVector& x) {
  RigidBodyState s;
  s.position_m = StateLayout::position(x);
  s.velocity_m_s = StateLayout::velocity(x);
  s.attitude = StateLayout::quaternion(x);
  s.body_rates_rad_s = StateLayout::body_rates(x);
  return s;
}

RigidBody::RigidBody(double mass_kg, const Eigen::Matrix3d& inertia_kg_m2, double gravity_m_s2)
    : mass_kg_(mass_kg),
      inertia_(inertia_kg_m2),
      inertia_inverse_(inertia_kg_m2.inverse()),
      gravity_m_s2_(0.0, 0.0, -gravity_m_s2) {}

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

double rotational_energy_J(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& w) {
  return 0.5 * w.dot(inertia * w);
}

}  // namespace rotorlab
