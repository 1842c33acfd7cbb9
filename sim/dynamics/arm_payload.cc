#include "sim/dynamics/arm_payload.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace rotorlab {
namespace {

// m (|d|^2 1 - d d^T): the inertia about a point of a mass m at d from it.
Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1> twist(const MultibodyState& s) {
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1> nu(6 + s.qd_rad_s.size());
  nu << s.base_rates_rad_s, s.base_velocity_m_s, s.qd_rad_s;
  return nu;
}

}  // namespace

std::vector<MultibodyLink> links_with_payload(std::vector<MultibodyLink> links, const ArmPayload& payload) {
  if (!payload.present() || links.empty()) return links;
  MultibodyLink& l = links.back();
  const double m = l.mass_kg + payload.mass_kg;
  const Eigen::Vector3d c = (l.mass_kg * l.com_m + payload.mass_kg * payload.offset_m) / m;
  l.inertia_kg_m2 += point_inertia(l.mass_kg, l.com_m - c) + point_inertia(payload.mass_kg, payload.offset_m - c);
  l.mass_kg = m;
  l.com_m = c;
  return links;
}

PointJacobian point_jacobian(const Multibody& tree, const JointVector& q_rad, size_t link, const Eigen::Vector3d& point_m) {
  MultibodyState at_origin;  // the base at the world origin, unturned: world poses are base coordinates
  at_origin.q_rad = q_rad;
  at_origin.qd_rad_s = JointVector::Zero(q_rad.size());
  const Multibody::Poses poses = tree.link_poses(at_origin);
  const Eigen::Vector3d r = poses[link + 1] * point_m;
  PointJacobian J = PointJacobian::Zero(3, tree.dof());
  J.leftCols<3>() << 0.0, r.z(), -r.y(), -r.z(), 0.0, r.x(), r.y(), -r.x(), 0.0;  // w x r = -[r]x w
  J.middleCols<3>(3).setIdentity();
  for (int j = static_cast<int>(link); j >= 0; j = tree.links()[static_cast<size_t>(j)].parent) {
    const Eigen::Isometry3d& pose = poses[static_cast<size_t>(j) + 1];  // the link frame sits on its joint
    J.col(6 + j) = (pose.linear() * tree.links()[static_cast<size_t>(j)].axis).cross(r - pose.translation());
  }
  return J;
}

Eigen::Vector3d payload_point_m(const Multibody& tree, const MultibodyState& s, const ArmPayload& payload) {
  return tree.link_poses(s)[static_cast<size_t>(tree.joint_count())] * payload.offset_m;
}

void attach_payload(const Multibody& before, const Multibody& after, const ArmPayload& payload, MultibodyState& s) {
  const size_t last = static_cast<size_t>(before.joint_count()) - 1;
  const PointJacobian J = point_jacobian(before, s.q_rad, last, payload.offset_m);
  const Eigen::Vector3d v_p_base = s.attitude.conjugate() * payload.velocity_m_s;
  using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
  const DofVector momentum = before.mass_matrix(s.q_rad) * twist(s) + J.transpose() * (payload.mass_kg * v_p_base);
  const DofVector nu = after.mass_matrix(s.q_rad).llt().solve(momentum);
  s.base_rates_rad_s = nu.head<3>();
  s.base_velocity_m_s = nu.segment<3>(3);
  s.qd_rad_s = nu.tail(nu.size() - 6);
}

PickupStep pickup_step(const ArmPayload& payload, double step_s) {
  PickupStep p;
  if (!payload.present()) return p;
  const double steps = payload.pickup_s / step_s;
  const double nearest = std::round(steps);
  if (std::abs(steps - nearest) <= 1e-9 * std::max(1.0, steps)) {
    p.step = static_cast<long long>(nearest);
  } else {
    p.step = static_cast<long long>(std::floor(steps));
    p.into_s = payload.pickup_s - static_cast<double>(p.step) * step_s;
  }
  return p;
}

}  // namespace rotorlab
