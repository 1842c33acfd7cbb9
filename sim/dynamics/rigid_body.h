#pragma once
// Rigid-body block ("Multirotor Dynamics", eq. 9, in Newton-Euler form) in a z-up world:
//   p' = v,   m v' = R F_body + m g + F_ext          (g = [0, 0, -g], F_ext in the world frame)
//   q' = 1/2 q (x) [0, w],   J w' = tau - w x J w + tau_ext   (w body rates, tau and tau_ext body frame)
// q is the unit quaternion body -> world (renormalised after each step by the simulator); roll/pitch/yaw
// are the ZYX Euler angles of R = Rz(yaw) Ry(pitch) Rx(roll).
// The forces come from the force elements (force_element.h): rotors, contact, aerodynamics, ...
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/rotations.h"
#include "sim/model/state_layout.h"

namespace rotorlab {

struct RigidBodyState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();  // world frame
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d body_rates_rad_s = Eigen::Vector3d::Zero();    // p, q, r
};

// Extra force/torque acting on the body, besides the body-frame force and torque.
struct ExternalLoad {
  Eigen::Vector3d force_world_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_N_m = Eigen::Vector3d::Zero();
};

// Packed rigid-body state: the base slots of StateLayout, [p(3) v(3) q(w x y z)(4) w(3)].
using RigidBodyVector = Eigen::Matrix<double, StateLayout::kBaseSize, 1>;
RigidBodyVector pack(const RigidBodyState& s);
RigidBodyState unpack(const RigidBodyVector& x);

class RigidBody {
 public:
  RigidBody(double mass_kg, const Eigen::Matrix3d& inertia_kg_m2, double gravity_m_s2);

  // Time derivative of the packed state for body force/torque (from the mixer) and external loads.
  template <class In, class Out>
  void derivative(const Eigen::MatrixBase<In>& x, const Eigen::Vector3d& force_body_N,
                  const Eigen::Vector3d& torque_body_N_m, const ExternalLoad& external,
                  Eigen::MatrixBase<Out> const& xdot_out) const;

  double mass_kg() const { return mass_kg_; }
  const Eigen::Matrix3d& inertia_kg_m2() const { return inertia_; }

 private:
  double mass_kg_;
  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inertia_inverse_;
  Eigen::Vector3d gravity_m_s2_;
};

// Rotational kinetic energy 1/2 w.(J w) [J].
double rotational_energy_J(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& w);

template <class In, class Out>
void RigidBody::derivative(const Eigen::MatrixBase<In>& x, const Eigen::Vector3d& force_body_N,
                           const Eigen::Vector3d& torque_body_N_m, const ExternalLoad& external,
                           Eigen::MatrixBase<Out> const& xdot_out) const {
  auto& xdot = const_cast<Eigen::MatrixBase<Out>&>(xdot_out);
  using L = StateLayout;
  const Eigen::Quaterniond q = L::quaternion(x);
  const Eigen::Vector3d w = L::body_rates(x);
  L::position(xdot) = L::velocity(x);
  L::velocity(xdot) = (q * force_body_N + external.force_world_N) / mass_kg_ + gravity_m_s2_;
  // q' = 1/2 q (x) [0, w]
  const Eigen::Quaterniond qw = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  L::quaternion_coeffs(xdot) << 0.5 * qw.w(), 0.5 * qw.x(), 0.5 * qw.y(), 0.5 * qw.z();
  L::body_rates(xdot) = inertia_inverse_ * (torque_body_N_m + external.torque_body_N_m - w.cross(inertia_ * w));
}

}  // namespace rotorlab
