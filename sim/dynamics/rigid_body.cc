#include "sim/dynamics/rigid_body.h"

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

double rotational_energy_J(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& w) {
  return 0.5 * w.dot(inertia * w);
}

}  // namespace rotorlab
