#include "sim/multibody.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rotorlab {
namespace {

// Featherstone's compact forms (Table 2.5): B_X_A = (E, r) with E turning A coordinates into B ones and r
// the origin of B in A coordinates; a rigid-body inertia as (m, h = m c, Ibar = inertia about the origin).
struct Transform {
  Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
};

using BodyInertia = Multibody::Inertia;

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// X m (a motion vector from A to B coordinates).
SpatialVector apply_motion(const Transform& X, const SpatialVector& m) {
  SpatialVector out;
  out.head<3>() = X.E * m.head<3>();
  out.tail<3>() = X.E * (m.tail<3>() - X.r.cross(m.head<3>()));
  return out;
}

// X^T f (a force vector from B back to A coordinates).
SpatialVector apply_force_transpose(const Transform& X, const SpatialVector& f) {
  SpatialVector out;
  out.tail<3>() = X.E.transpose() * f.tail<3>();
  out.head<3>() = X.E.transpose() * f.head<3>() + X.r.cross(out.tail<3>());
  return out;
}

// I v (momentum of a body moving at v).
SpatialVector apply_inertia(const BodyInertia& I, const SpatialVector& v) {
  SpatialVector out;
  out.head<3>() = I.Ibar * v.head<3>() + I.h.cross(v.tail<3>());
  out.tail<3>() = I.m * v.tail<3>() - I.h.cross(v.head<3>());
  return out;
}

// X^T I X: an inertia given in B coordinates expressed in A coordinates.
BodyInertia transform_inertia(const Transform& X, const BodyInertia& I) {
  BodyInertia out;
  out.m = I.m;
  const Eigen::Vector3d Eh = X.E.transpose() * I.h;
  out.h = Eh + I.m * X.r;
  // skew(a) skew(b) = b a^T - (a.b) 1, so the two skew products need no 3x3 multiplications.
  const double rr = X.r.dot(Eh) + out.h.dot(X.r);
  out.Ibar.noalias() = X.E.transpose() * (I.Ibar * X.E);
  out.Ibar -= Eh * X.r.transpose() + X.r * out.h.transpose();
  out.Ibar.diagonal().array() += rr;
  return out;
}

void add_inertia(BodyInertia& to, const BodyInertia& I) {
  to.m += I.m;
  to.h += I.h;
  to.Ibar += I.Ibar;
}

// v x m (motion cross product) and v x* f (force cross product).
SpatialVector cross_motion(const SpatialVector& v, const SpatialVector& m) {
  SpatialVector out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

SpatialVector cross_force(const SpatialVector& v, const SpatialVector& f) {
  SpatialVector out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

BodyInertia body_inertia(double mass_kg, const Eigen::Vector3d& com_m, const Eigen::Matrix3d& inertia_com) {
  BodyInertia I;
  I.m = mass_kg;
  I.h = mass_kg * com_m;
  I.Ibar = inertia_com - mass_kg * skew(com_m) * skew(com_m);  // parallel axis theorem
  return I;
}

SpatialVector joint_motion(const Eigen::Vector3d& axis) {
  SpatialVector s;
  s << axis, Eigen::Vector3d::Zero();
  return s;
}

}  // namespace

struct Multibody::Kinematics {
  std::array<Transform, kMaxJoints> X;        // parent -> link i
  std::array<SpatialVector, kMaxJoints> v;    // link velocity, link coordinates
  std::array<SpatialVector, kMaxJoints> c;    // v_i x s_i qd_i (velocity-product acceleration)
  SpatialVector v0;                           // base twist
  SpatialVector lift;                         // -g (upwards), base coordinates: the world's fictitious acceleration
};

std::vector<MultibodyLink> arm_links(const ArmConfig& arm) {
  std::vector<MultibodyLink> links;
  for (size_t j = 0; j < arm.links.size(); ++j) {
    const ArmLink& a = arm.links[j];
    MultibodyLink l;
    l.parent = static_cast<int>(j) - 1;
    if (j == 0) {
      const Eigen::Vector3d& rpy = arm.mount_roll_pitch_yaw_rad;
      l.parent_from_joint = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
      l.origin_m = arm.mount_position_m;
    } else {
      l.origin_m = arm.links[j - 1].offset_m;
    }
    l.axis = a.axis.normalized();
    l.mass_kg = a.mass_kg;
    l.com_m = a.com_m;
    l.inertia_kg_m2 = a.inertia_kg_m2;
    links.push_back(l);
  }
  return links;
}

Multibody::Multibody(double base_mass_kg, const Eigen::Matrix3d& base_inertia_kg_m2, std::vector<MultibodyLink> links,
                     double gravity_m_s2)
    : links_(std::move(links)), base_mass_kg_(base_mass_kg), base_inertia_(base_inertia_kg_m2), gravity_m_s2_(gravity_m_s2) {
  if (links_.size() > static_cast<size_t>(kMaxJoints)) {
    throw std::logic_error("Multibody: at most " + std::to_string(kMaxJoints) + " joints");
  }
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].parent >= static_cast<int>(i)) throw std::logic_error("Multibody: a link's parent must come first");
    I_[i] = body_inertia(links_[i].mass_kg, links_[i].com_m, links_[i].inertia_kg_m2);
  }
  I0_ = body_inertia(base_mass_kg_, Eigen::Vector3d::Zero(), base_inertia_);
}

double Multibody::total_mass_kg() const {
  double m = base_mass_kg_;
  for (const MultibodyLink& l : links_) m += l.mass_kg;
  return m;
}

void Multibody::kinematics(const MultibodyState& s, Kinematics& k) const {
  k.v0 << s.base_rates_rad_s, s.base_velocity_m_s;
  k.lift << Eigen::Vector3d::Zero(), s.attitude.conjugate() * Eigen::Vector3d(0.0, 0.0, gravity_m_s2_);
  for (size_t i = 0; i < links_.size(); ++i) {
    const MultibodyLink& l = links_[i];
    const auto e = static_cast<Eigen::Index>(i);
    const Eigen::Matrix3d parent_from_link = l.parent_from_joint * Eigen::AngleAxisd(s.q_rad[e], l.axis).toRotationMatrix();
    k.X[i].E = parent_from_link.transpose();
    k.X[i].r = l.origin_m;
    const SpatialVector& vp = l.parent < 0 ? k.v0 : k.v[static_cast<size_t>(l.parent)];
    const SpatialVector vj = joint_motion(l.axis) * s.qd_rad_s[e];
    k.v[i] = apply_motion(k.X[i], vp) + vj;
    k.c[i] = cross_motion(k.v[i], vj);
  }
}

MultibodyState multibody_state(const StateLayout& layout, const Eigen::Ref<const Eigen::VectorXd>& x) {
  MultibodyState s;
  s.position_m = StateLayout::position(x);
  s.attitude = StateLayout::quaternion(x);
  s.base_rates_rad_s = StateLayout::body_rates(x);
  s.base_velocity_m_s = s.attitude.conjugate() * Eigen::Vector3d(StateLayout::velocity(x));
  s.q_rad = layout.joint_q(x);
  s.qd_rad_s = layout.joint_qd(x);
  return s;
}

void Multibody::derivative(const StateLayout& layout, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const SpatialVector& base_wrench, const JointVector& tau_N_m,
                           Eigen::Ref<Eigen::VectorXd> xdot) const {
  using L = StateLayout;
  const MultibodyState s = multibody_state(layout, x);
  MultibodyAcceleration acc;
  forward_dynamics(s, base_wrench, tau_N_m, acc);
  const Eigen::Vector3d& w = s.base_rates_rad_s;
  L::position(xdot) = L::velocity(x);
  L::velocity(xdot) = s.attitude * (acc.base.tail<3>() + w.cross(s.base_velocity_m_s));
  const Eigen::Quaterniond qw = s.attitude * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  L::quaternion_coeffs(xdot) << 0.5 * qw.w(), 0.5 * qw.x(), 0.5 * qw.y(), 0.5 * qw.z();
  L::body_rates(xdot) = acc.base.head<3>();
  layout.joint_q(xdot) = s.qd_rad_s;
  layout.joint_qd(xdot) = acc.qdd_rad_s2;
}

MassMatrix Multibody::mass_matrix(const JointVector& q_rad) const {
  MultibodyState s;
  s.q_rad = q_rad;
  s.qd_rad_s = JointVector::Zero(q_rad.size());
  Kinematics k;
  kinematics(s, k);
  // Composite inertias, leaves first (CRBA, Featherstone Table 6.2 with the base as a 6-DoF joint).
  std::array<BodyInertia, kMaxJoints> Ic = I_;
  BodyInertia Ic0 = I0_;
  const auto n = links_.size();
  for (size_t i = n; i-- > 0;) {
    const BodyInertia up = transform_inertia(k.X[i], Ic[i]);
    if (links_[i].parent < 0) {
      add_inertia(Ic0, up);
    } else {
      add_inertia(Ic[static_cast<size_t>(links_[i].parent)], up);
    }
  }
  MassMatrix H = MassMatrix::Zero(dof(), dof());
  H.topLeftCorner<3, 3>() = Ic0.Ibar;
  H.block<3, 3>(0, 3) = skew(Ic0.h);
  H.block<3, 3>(3, 0) = -skew(Ic0.h);
  H.block<3, 3>(3, 3) = Ic0.m * Eigen::Matrix3d::Identity();
  for (size_t i = 0; i < n; ++i) {
    const auto row = static_cast<Eigen::Index>(6 + i);
    SpatialVector F = apply_inertia(Ic[i], joint_motion(links_[i].axis));
    H(row, row) = links_[i].axis.dot(F.head<3>());
    size_t j = i;
    while (links_[j].parent >= 0) {
      F = apply_force_transpose(k.X[j], F);
      j = static_cast<size_t>(links_[j].parent);
      const auto col = static_cast<Eigen::Index>(6 + j);
      H(row, col) = H(col, row) = links_[j].axis.dot(F.head<3>());
    }
    F = apply_force_transpose(k.X[j], F);
    H.block<6, 1>(0, row) = F;
    H.block<1, 6>(row, 0) = F.transpose();
  }
  return H;
}

// One pass of each algorithm over one kinematics evaluation: the RNEA bias forces and the CRBA composite
// inertias in the same backward sweep, then H [a_b; qdd] = rhs solved by blocks. The base block of H is
// the whole tree's composite rigid-body inertia Ic0, whose inverse is closed form (solve_composite), so
// only the n x n Schur complement S = H_jj - F^T Ic0^-1 F needs a factorisation:
//   qdd = S^-1 (rhs_j - F^T Ic0^-1 rhs_b),   a_b = Ic0^-1 (rhs_b - F qdd).
void Multibody::forward_dynamics(const MultibodyState& s, const SpatialVector& base_wrench, const JointVector& tau_N_m,
                                 MultibodyAcceleration& out) const {
  Kinematics k;
  kinematics(s, k);
  const auto n = links_.size();
  const auto nj = joint_count();
  const SpatialVector a0 = k.lift;
  SpatialVector f0 = apply_inertia(I0_, a0) + cross_force(k.v0, apply_inertia(I0_, k.v0));
  std::array<SpatialVector, kMaxJoints> a, f;
  for (size_t i = 0; i < n; ++i) {
    const int p = links_[i].parent;
    a[i] = apply_motion(k.X[i], p < 0 ? a0 : a[static_cast<size_t>(p)]) + k.c[i];
    f[i] = apply_inertia(I_[i], a[i]) + cross_force(k.v[i], apply_inertia(I_[i], k.v[i]));
  }
  std::array<BodyInertia, kMaxJoints> Ic = I_;
  BodyInertia Ic0 = I0_;
  JointVector rhs_j = tau_N_m;
  for (size_t i = n; i-- > 0;) {
    rhs_j[static_cast<Eigen::Index>(i)] -= links_[i].axis.dot(f[i].head<3>());
    const SpatialVector up = apply_force_transpose(k.X[i], f[i]);
    const BodyInertia Iup = transform_inertia(k.X[i], Ic[i]);
    const int p = links_[i].parent;
    if (p < 0) {
      f0 += up;
      add_inertia(Ic0, Iup);
    } else {
      f[static_cast<size_t>(p)] += up;
      add_inertia(Ic[static_cast<size_t>(p)], Iup);
    }
  }
  // F (6 x n, base coordinates) and H_jj.
  std::array<SpatialVector, kMaxJoints> F;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints> Hjj(nj, nj);
  for (size_t i = 0; i < n; ++i) {
    SpatialVector Fi = apply_inertia(Ic[i], joint_motion(links_[i].axis));
    const auto row = static_cast<Eigen::Index>(i);
    Hjj(row, row) = links_[i].axis.dot(Fi.head<3>());
    size_t j = i;
    while (links_[j].parent >= 0) {
      Fi = apply_force_transpose(k.X[j], Fi);
      j = static_cast<size_t>(links_[j].parent);
      const auto col = static_cast<Eigen::Index>(j);
      Hjj(row, col) = Hjj(col, row) = links_[j].axis.dot(Fi.head<3>());
    }
    F[i] = apply_force_transpose(k.X[j], Fi);
  }
  // Ic0^-1 y for Ic0 = (m, h = m c, Ibar): w = Ic^-1 (n - c x f) with Ic the inertia about the composite
  // CoM, v = (f + h x w) / m (the two block rows of Ic0 [w; v] = [n; f]).
  const double m = Ic0.m;
  const Eigen::Vector3d c = Ic0.h / m;
  Eigen::Matrix3d Ic_com = Ic0.Ibar + m * c * c.transpose();  // Ibar + m skew(c) skew(c)
  Ic_com.diagonal().array() -= m * c.squaredNorm();
  const Eigen::Matrix3d Ic_com_inverse = Ic_com.inverse();
  const auto solve_composite = [&](const SpatialVector& y) {
    SpatialVector x;
    x.head<3>() = Ic_com_inverse * (y.head<3>() - c.cross(y.tail<3>()));
    x.tail<3>() = (y.tail<3>() + Ic0.h.cross(x.head<3>())) / m;
    return x;
  };
  const SpatialVector z = solve_composite(base_wrench - f0);
  std::array<SpatialVector, kMaxJoints> Y;
  for (size_t i = 0; i < n; ++i) Y[i] = solve_composite(F[i]);
  for (size_t i = 0; i < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    rhs_j[r] -= F[i].dot(z);
    for (size_t j = 0; j <= i; ++j) {
      const auto col = static_cast<Eigen::Index>(j);
      Hjj(r, col) -= F[i].dot(Y[j]);
      if (j != i) Hjj(col, r) = Hjj(r, col);
    }
  }
  out.qdd_rad_s2 = Hjj.llt().solve(rhs_j);
  out.base = z;
  for (size_t i = 0; i < n; ++i) out.base -= Y[i] * out.qdd_rad_s2[static_cast<Eigen::Index>(i)];
}

void Multibody::inverse_dynamics(const MultibodyState& s, const MultibodyAcceleration& acc, SpatialVector& base_wrench,
                                 JointVector& tau_N_m, SpatialVector* arm_on_base) const {
  Kinematics k;
  kinematics(s, k);
  // RNEA (Featherstone Table 5.1): gravity as an upward acceleration of the world under the base.
  const SpatialVector a0 = acc.base + k.lift;
  SpatialVector f0 = apply_inertia(I0_, a0) + cross_force(k.v0, apply_inertia(I0_, k.v0));
  std::array<SpatialVector, kMaxJoints> a, f;
  const auto n = links_.size();
  for (size_t i = 0; i < n; ++i) {
    const MultibodyLink& l = links_[i];
    const SpatialVector& ap = l.parent < 0 ? a0 : a[static_cast<size_t>(l.parent)];
    a[i] = apply_motion(k.X[i], ap) + joint_motion(l.axis) * acc.qdd_rad_s2[static_cast<Eigen::Index>(i)] + k.c[i];
    f[i] = apply_inertia(I_[i], a[i]) + cross_force(k.v[i], apply_inertia(I_[i], k.v[i]));
  }
  tau_N_m.resize(joint_count());
  SpatialVector on_base = SpatialVector::Zero();
  for (size_t i = n; i-- > 0;) {
    tau_N_m[static_cast<Eigen::Index>(i)] = links_[i].axis.dot(f[i].head<3>());
    const SpatialVector up = apply_force_transpose(k.X[i], f[i]);
    if (links_[i].parent < 0) {
      on_base += up;
    } else {
      f[static_cast<size_t>(links_[i].parent)] += up;
    }
  }
  base_wrench = f0 + on_base;
  if (arm_on_base != nullptr) *arm_on_base = -on_base;
}

Multibody::Poses Multibody::link_poses(const MultibodyState& s) const {
  Poses poses;
  poses[0] = Eigen::Isometry3d::Identity();
  poses[0].linear() = s.attitude.toRotationMatrix();
  poses[0].translation() = s.position_m;
  for (size_t i = 0; i < links_.size(); ++i) {
    const MultibodyLink& l = links_[i];
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = l.parent_from_joint * Eigen::AngleAxisd(s.q_rad[static_cast<Eigen::Index>(i)], l.axis).toRotationMatrix();
    local.translation() = l.origin_m;
    poses[i + 1] = poses[static_cast<size_t>(l.parent + 1)] * local;
  }
  return poses;
}

MultibodyMomentum Multibody::momentum(const MultibodyState& s) const {
  Kinematics k;
  kinematics(s, k);
  const Poses poses = link_poses(s);
  MultibodyMomentum out;
  const auto add_body = [&](const Eigen::Isometry3d& pose, const SpatialVector& v, double m, const Eigen::Vector3d& c,
                            const Eigen::Matrix3d& Ic) {
    const Eigen::Vector3d w = v.head<3>();
    const Eigen::Vector3d vc = v.tail<3>() + w.cross(c);  // CoM velocity, body coordinates
    const Eigen::Matrix3d R = pose.linear();
    const Eigen::Vector3d c_world = pose * c;
    out.linear_N_s += m * (R * vc);
    out.angular_N_m_s += c_world.cross(m * (R * vc)) + R * (Ic * w);
    out.kinetic_J += 0.5 * m * vc.squaredNorm() + 0.5 * w.dot(Ic * w);
    out.potential_J += m * gravity_m_s2_ * c_world.z();
  };
  add_body(poses[0], k.v0, base_mass_kg_, Eigen::Vector3d::Zero(), base_inertia_);
  for (size_t i = 0; i < links_.size(); ++i) {
    add_body(poses[i + 1], k.v[i], links_[i].mass_kg, links_[i].com_m, links_[i].inertia_kg_m2);
  }
  return out;
}

}  // namespace rotorlab
