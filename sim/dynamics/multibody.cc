#include "sim/dynamics/multibody.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace rotorlab {
namespace {

// Featherstone's compact forms (Table 2.5): B_X_A = (E, r) with E turning A coordinates into B ones and r
// the origin of B in A coordinates; a rigid-body inertia as (m, h = m c, Ibar = inertia about the origin).
// Here E is kept as its transpose R = E^T (link axes in base coordinates), which is what the joint
// rotations give. Spatial vectors are held as two 3-vectors (Spatial, [angular; linear] as SpatialVector):
// the compiler keeps those in registers, where the halves of a 6-vector go through memory. The helpers run
// several times per link in every evaluation (four per RK4 step), so they are forced inline.
struct Transform {  // uninitialised, like Multibody::Inertia
  Eigen::Matrix3d R;  // E^T: base_from_link
  Eigen::Vector3d r;
};

struct Spatial {  // a motion or force vector [ang; lin]; uninitialised like Eigen's types
  Eigen::Vector3d ang, lin;
};

using BodyInertia = Multibody::Inertia;
using Symmetric3 = Multibody::Symmetric3;

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

Symmetric3 symmetric3(const Eigen::Matrix3d& A) { return Symmetric3{A(0, 0), A(1, 1), A(2, 2), A(0, 1), A(0, 2), A(1, 2)}; }
Eigen::Matrix3d matrix3(const Symmetric3& S) {
  Eigen::Matrix3d A;
  A << S.xx, S.xy, S.xz, S.xy, S.yy, S.yz, S.xz, S.yz, S.zz;
  return A;
}

// S v.
[[gnu::always_inline]] inline Eigen::Vector3d operator*(const Symmetric3& S, const Eigen::Vector3d& v) {
  return Eigen::Vector3d(S.xx * v.x() + S.xy * v.y() + S.xz * v.z(), S.xy * v.x() + S.yy * v.y() + S.yz * v.z(),
                         S.xz * v.x() + S.yz * v.y() + S.zz * v.z());
}

[[gnu::always_inline]] inline void operator+=(Symmetric3& A, const Symmetric3& B) {
  A.xx += B.xx;
  A.yy += B.yy;
  A.zz += B.zz;
  A.xy += B.xy;
  A.xz += B.xz;
  A.yz += B.yz;
}

// R S R^T: T = R S (a full 3x3), then only the six distinct entries of T R^T.
[[gnu::always_inline]] inline Symmetric3 rotate(const Eigen::Matrix3d& R, const Symmetric3& S) {
  Eigen::Matrix3d T;
  for (int i = 0; i < 3; ++i) {
    T(i, 0) = R(i, 0) * S.xx + R(i, 1) * S.xy + R(i, 2) * S.xz;
    T(i, 1) = R(i, 0) * S.xy + R(i, 1) * S.yy + R(i, 2) * S.yz;
    T(i, 2) = R(i, 0) * S.xz + R(i, 1) * S.yz + R(i, 2) * S.zz;
  }
  const auto entry = [&](int i, int j) { return T(i, 0) * R(j, 0) + T(i, 1) * R(j, 1) + T(i, 2) * R(j, 2); };
  return Symmetric3{entry(0, 0), entry(1, 1), entry(2, 2), entry(0, 1), entry(0, 2), entry(1, 2)};
}

// S^-1 by the adjugate (S symmetric positive definite here: a composite inertia about its CoM).
[[gnu::always_inline]] inline Symmetric3 inverse(const Symmetric3& S) {
  const double cxx = S.yy * S.zz - S.yz * S.yz, cxy = S.xz * S.yz - S.xy * S.zz, cxz = S.xy * S.yz - S.xz * S.yy;
  const double inverse_det = 1.0 / (S.xx * cxx + S.xy * cxy + S.xz * cxz);
  return Symmetric3{cxx * inverse_det, (S.xx * S.zz - S.xz * S.xz) * inverse_det, (S.xx * S.yy - S.xy * S.xy) * inverse_det,
                    cxy * inverse_det, cxz * inverse_det, (S.xy * S.xz - S.xx * S.yz) * inverse_det};
}

[[gnu::always_inline]] inline Spatial spatial(const SpatialVector& v) { return Spatial{v.head<3>(), v.tail<3>()}; }
[[gnu::always_inline]] inline SpatialVector vector6(const Spatial& s) {
  SpatialVector v;
  v << s.ang, s.lin;
  return v;
}

[[gnu::always_inline]] inline Spatial operator+(const Spatial& a, const Spatial& b) { return Spatial{a.ang + b.ang, a.lin + b.lin}; }
[[gnu::always_inline]] inline Spatial operator-(const Spatial& a, const Spatial& b) { return Spatial{a.ang - b.ang, a.lin - b.lin}; }
[[gnu::always_inline]] inline void operator+=(Spatial& a, const Spatial& b) {
  a.ang += b.ang;
  a.lin += b.lin;
}
[[gnu::always_inline]] inline double dot(const Spatial& a, const Spatial& b) { return a.ang.dot(b.ang) + a.lin.dot(b.lin); }

[[gnu::always_inline]] inline Spatial scaled(const Spatial& a, double k) { return Spatial{a.ang * k, a.lin * k}; }

// v x m, the motion cross product: [w x m_ang; w x m_lin + v x m_ang] (Featherstone eq. 2.31).
[[gnu::always_inline]] inline Spatial cross_motion(const Spatial& v, const Spatial& m) {
  return Spatial{v.ang.cross(m.ang), v.ang.cross(m.lin) + v.lin.cross(m.ang)};
}

// I v (momentum of a body moving at v).
[[gnu::always_inline]] inline Spatial apply_inertia(const BodyInertia& I, const Spatial& v) {
  return Spatial{I.Ibar * v.ang + I.h.cross(v.lin), I.m * v.lin - I.h.cross(v.ang)};
}

// X^T I X: an inertia given in B coordinates expressed in A coordinates (Featherstone eq. 2.66 in compact
// form). With u = R h: h' = u + m r and Ibar' = R Ibar R^T - (u r^T + r h'^T) + (r.u + h'.r) 1, since
// skew(a) skew(b) = b a^T - (a.b) 1. With w = u + m r / 2 the shift is symmetric on its face:
// Ibar' = R Ibar R^T + 2 (r.w) 1 - (w r^T + r w^T).
[[gnu::always_inline]] inline BodyInertia transform_inertia(const Transform& X, const BodyInertia& I) {
  BodyInertia out;
  out.m = I.m;
  const Eigen::Vector3d u = X.R * I.h;
  out.h = u + I.m * X.r;
  const Eigen::Vector3d w = u + (0.5 * I.m) * X.r;
  const Eigen::Vector3d& r = X.r;
  const double d = 2.0 * r.dot(w);
  Symmetric3 S = rotate(X.R, I.Ibar);
  S.xx += d - 2.0 * w.x() * r.x();
  S.yy += d - 2.0 * w.y() * r.y();
  S.zz += d - 2.0 * w.z() * r.z();
  S.xy -= w.x() * r.y() + r.x() * w.y();
  S.xz -= w.x() * r.z() + r.x() * w.z();
  S.yz -= w.y() * r.z() + r.y() * w.z();
  out.Ibar = S;
  return out;
}

[[gnu::always_inline]] inline void add_inertia(BodyInertia& to, const BodyInertia& I) {
  to.m += I.m;
  to.h += I.h;
  to.Ibar += I.Ibar;
}

// S += k T.
[[gnu::always_inline]] inline void add_scaled(Symmetric3& S, double k, const Symmetric3& T) {
  S.xx += k * T.xx;
  S.yy += k * T.yy;
  S.zz += k * T.zz;
  S.xy += k * T.xy;
  S.xz += k * T.xz;
  S.yz += k * T.yz;
}

// The force a body of inertia I needs for acceleration a at velocity v: I a + v x* I v (Table 5.1), with
// v x* f = [w x n + v x f; w x f].
[[gnu::always_inline]] inline Spatial body_force(const BodyInertia& I, const Spatial& a, const Spatial& v) {
  const Spatial Iv = apply_inertia(I, v);
  const Spatial Ia = apply_inertia(I, a);
  return Spatial{Ia.ang + v.ang.cross(Iv.ang) + v.lin.cross(Iv.lin), Ia.lin + v.ang.cross(Iv.lin)};
}

BodyInertia body_inertia(double mass_kg, const Eigen::Vector3d& com_m, const Eigen::Matrix3d& inertia_com) {
  BodyInertia I;
  I.m = mass_kg;
  I.h = mass_kg * com_m;
  I.Ibar = symmetric3(inertia_com - mass_kg * skew(com_m) * skew(com_m));  // parallel axis theorem
  return I;
}

// R^T [0, 0, g] for the unit quaternion q (R's last row, times g): the world's upward acceleration in base
// coordinates.
Eigen::Vector3d lift_in_base(const Eigen::Quaterniond& q, double g) {
  return g * Eigen::Vector3d(2.0 * (q.x() * q.z() - q.w() * q.y()), 2.0 * (q.y() * q.z() + q.w() * q.x()),
                             1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y()));
}

// A x = b solved in b by the factorisation A = L D L^T, L unit lower triangular (kept in A's lower
// triangle), D diagonal (d, and its inverse): no square roots and one division per row, both
// slow next to the multiplications here. N <= kMaxJoints is a template parameter, so the loops unroll for
// the few joints an arm has. H is symmetric positive definite, so is its Schur complement; a singular one
// gives infinities and NaN, which the run's divergence check reports.
template <int N>
using JointArray = std::array<double, static_cast<size_t>(N)>;
template <int N>
using JointMatrix = std::array<JointArray<N>, static_cast<size_t>(N)>;

template <int N>
void ldlt_solve(JointMatrix<N>& A, JointArray<N>& b) {
  JointArray<N> d, inverse_d;
  for (int j = 0; j < N; ++j) {
    d[j] = A[j][j];
    for (int k = 0; k < j; ++k) d[j] -= A[j][k] * A[j][k] * d[k];
    inverse_d[j] = 1.0 / d[j];
    for (int i = j + 1; i < N; ++i) {
      for (int k = 0; k < j; ++k) A[i][j] -= A[i][k] * A[j][k] * d[k];
      A[i][j] *= inverse_d[j];
    }
  }
  for (int i = 0; i < N; ++i) {  // L y = b
    for (int k = 0; k < i; ++k) b[i] -= A[i][k] * b[k];
  }
  for (int i = N; i-- > 0;) {  // L^T x = D^-1 y
    b[i] *= inverse_d[i];
    for (int k = i + 1; k < N; ++k) b[i] -= A[k][i] * b[k];
  }
}

}  // namespace

// Every quantity of one evaluation in base coordinates, about the base origin (the "base frame" of
// Featherstone sec. 9.3 used for the whole tree): a link's velocity, bias acceleration, axis and inertia
// are each expressed there once, so the RNEA's backward sweep and the CRBA's composite inertias are plain
// sums and the joint columns of H need no transform up the chain. The price, turning each link's inertia
// into base coordinates, is the one transform per link that the composite inertias need anyway.
struct Multibody::Kinematics {
  std::array<Transform, kMaxJoints> X;     // link i's internal axes (R) and origin (r) in base coordinates
  std::array<Spatial, kMaxJoints> s;       // joint i's motion subspace [z_i; r_i x z_i], z_i its unit axis
  std::array<Spatial, kMaxJoints> v;       // link velocity
  std::array<Spatial, kMaxJoints> c;       // v_i x s_i qd_i (velocity-product acceleration)
  std::array<BodyInertia, kMaxJoints> I;   // link inertia
  Spatial v0;                              // base twist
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
    const MultibodyLink& l = links_[i];
    if (l.parent >= static_cast<int>(i)) throw std::logic_error("Multibody: a link's parent must come first");
    parent_[i] = l.parent;
    InternalLink& in = internal_[i];
    in.C = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), l.axis).toRotationMatrix();
    const Eigen::Matrix3d parent_C = l.parent < 0 ? Eigen::Matrix3d::Identity() : internal_[static_cast<size_t>(l.parent)].C;
    in.joint_frame = parent_C.transpose() * l.parent_from_joint * in.C;
    in.origin = parent_C.transpose() * l.origin_m;
    in.com = in.C.transpose() * l.com_m;
    in.inertia_com = in.C.transpose() * l.inertia_kg_m2 * in.C;
    I_[i] = body_inertia(l.mass_kg, in.com, in.inertia_com);
    if (l.parent < 0) on_base_[i] = inertia_on_base(in, I_[i]);
  }
  I0_ = body_inertia(base_mass_kg_, Eigen::Vector3d::Zero(), base_inertia_);
  inverse_total_mass_ = 1.0 / total_mass_kg();
}

// X^T I X for X = (J Rz(q), o) as a polynomial in c = cos q, s = sin q. With Rz(q) = P0 + c Pc + s Ps
// (P0 = e_z e_z^T, Pc = diag(1, 1, 0), Ps the quarter turn in the xy plane), R = B0 + c Bc + s Bs with
// B = J P. The rotated inertia R S R^T then has terms in 1, c, s, c^2, s^2 and cs, and c^2 = (1 + cos 2q) / 2,
// s^2 = (1 - cos 2q) / 2, cs = sin 2q / 2. The shift of transform_inertia() is linear in u = R h, so it
// adds to the 1, c and s terms.
Multibody::InertiaOnBase Multibody::inertia_on_base(const InternalLink& in, const Inertia& I) {
  Eigen::Matrix3d Pc = Eigen::Matrix3d::Zero(), Ps = Eigen::Matrix3d::Zero(), P0 = Eigen::Matrix3d::Zero();
  P0(2, 2) = 1.0;
  Pc(0, 0) = Pc(1, 1) = 1.0;
  Ps(1, 0) = 1.0;
  Ps(0, 1) = -1.0;
  const Eigen::Matrix3d B0 = in.joint_frame * P0, Bc = in.joint_frame * Pc, Bs = in.joint_frame * Ps;
  const Eigen::Matrix3d S = matrix3(I.Ibar);
  const auto sandwich = [&](const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) -> Eigen::Matrix3d {
    return A * S * B.transpose() + B * S * A.transpose();
  };
  const Eigen::Vector3d& r = in.origin;
  // 2 (r.w) 1 - (w r^T + r w^T), transform_inertia()'s shift, for w = u + m r / 2.
  const auto shift = [&](const Eigen::Vector3d& w) -> Eigen::Matrix3d {
    return 2.0 * r.dot(w) * Eigen::Matrix3d::Identity() - (w * r.transpose() + r * w.transpose());
  };
  const Eigen::Matrix3d cc = Bc * S * Bc.transpose(), ss = Bs * S * Bs.transpose();
  InertiaOnBase P;
  P.constant.m = I.m;
  P.constant.h = B0 * I.h + I.m * r;
  P.h_c = Bc * I.h;
  P.h_s = Bs * I.h;
  P.constant.Ibar = symmetric3(B0 * S * B0.transpose() + 0.5 * (cc + ss) + shift(B0 * I.h + 0.5 * I.m * r));
  P.I_c = symmetric3(sandwich(B0, Bc) + shift(P.h_c));
  P.I_s = symmetric3(sandwich(B0, Bs) + shift(P.h_s));
  P.I_2c = symmetric3(0.5 * (cc - ss));
  P.I_2s = symmetric3(0.5 * sandwich(Bc, Bs));
  return P;
}

double Multibody::total_mass_kg() const {
  double m = base_mass_kg_;
  for (const MultibodyLink& l : links_) m += l.mass_kg;
  return m;
}

// A link-on-the-base's inertia at c = cos q, s = sin q (see Multibody::InertiaOnBase).
[[gnu::always_inline]] inline BodyInertia evaluate(const Multibody::InertiaOnBase& P, double c, double s) {
  BodyInertia I = P.constant;
  I.h += c * P.h_c + s * P.h_s;
  add_scaled(I.Ibar, c, P.I_c);
  add_scaled(I.Ibar, s, P.I_s);
  add_scaled(I.Ibar, c * c - s * s, P.I_2c);
  add_scaled(I.Ibar, 2.0 * c * s, P.I_2s);
  return I;
}

// Outwards from the base (Featherstone Table 5.1's forward pass in base coordinates). Link i's axes are
// R_i = R_p J_i Rz(q_i) (J_i its constant joint frame, Rz's columns (c, s, 0), (-s, c, 0), (0, 0, 1) mix
// the first two columns of R_p J_i), its origin r_i = r_p + R_p o_i; its axis z_i = R_i e_z, the last
// column, does not depend on q_i. Velocities add along the chain, v_i = v_p + s_i qd_i, and
// c_i = v_i x s_i qd_i = v_p x s_i qd_i (s_i x s_i = 0). N = joint_count(), a template parameter so the
// loop unrolls (see with_joint_count()).
template <int N>
void Multibody::kinematics_n(const Eigen::Vector3d& w, const Eigen::Vector3d& v_b, const double* q_rad,
                             const double* qd_rad_s, Kinematics& k) const {
  k.v0 = Spatial{w, v_b};
  for (size_t i = 0; i < static_cast<size_t>(N); ++i) {
    const int p = parent_[i];
    const InternalLink& in = internal_[i];
    Transform& X = k.X[i];
    Eigen::Matrix3d A;  // R_p J_i
    if (p < 0) {
      A = in.joint_frame;
      X.r = in.origin;
    } else {
      const Transform& Xp = k.X[static_cast<size_t>(p)];
      A = Xp.R * in.joint_frame;
      X.r = Xp.r + Xp.R * in.origin;
    }
    const double c = std::cos(q_rad[i]), sn = std::sin(q_rad[i]);
    X.R.col(0) = c * A.col(0) + sn * A.col(1);
    X.R.col(1) = c * A.col(1) - sn * A.col(0);
    X.R.col(2) = A.col(2);
    const Spatial s{A.col(2), X.r.cross(A.col(2))};
    k.s[i] = s;
    const Spatial& vp = p < 0 ? k.v0 : k.v[static_cast<size_t>(p)];
    const double qd = qd_rad_s[i];
    k.c[i] = scaled(cross_motion(vp, s), qd);
    k.v[i] = vp + scaled(s, qd);
    if (p < 0) {
      k.I[i] = evaluate(on_base_[i], c, sn);
    } else {
      k.I[i] = transform_inertia(X, I_[i]);
    }
  }
}

// f(std::integral_constant<int, n>{}) for n = 0 .. kMaxJoints: the evaluations' instance for n joints.
template <class F>
void with_joint_count(Eigen::Index n, const F& f) {
  static_assert(kMaxJoints == 8, "one case per joint count");
  switch (n) {
    case 0: f(std::integral_constant<int, 0>{}); break;
    case 1: f(std::integral_constant<int, 1>{}); break;
    case 2: f(std::integral_constant<int, 2>{}); break;
    case 3: f(std::integral_constant<int, 3>{}); break;
    case 4: f(std::integral_constant<int, 4>{}); break;
    case 5: f(std::integral_constant<int, 5>{}); break;
    case 6: f(std::integral_constant<int, 6>{}); break;
    case 7: f(std::integral_constant<int, 7>{}); break;
    default: f(std::integral_constant<int, 8>{}); break;
  }
}

void Multibody::kinematics(const Eigen::Vector3d& w, const Eigen::Vector3d& v_b, const double* q_rad,
                           const double* qd_rad_s, Kinematics& k) const {
  with_joint_count(joint_count(), [&](auto N) { kinematics_n<N()>(w, v_b, q_rad, qd_rad_s, k); });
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

// The attitude's rotation matrix is formed once and serves the three base-frame conversions (velocity in,
// gravity in, acceleration out). Flattened (kinematics_n and solve_n inlined): the per-link quantities then
// pass from one to the other mostly in registers, about 2 % fewer instructions per RK4 step.
template <int N>
[[gnu::flatten]] void Multibody::derivative_n(const StateLayout& layout, const Eigen::Ref<const Eigen::VectorXd>& x,
                                              const SpatialVector& base_wrench, const JointVector& tau_N_m,
                                              Eigen::Ref<Eigen::VectorXd> xdot) const {
  using L = StateLayout;
  const Eigen::Quaterniond q = L::quaternion(x);
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d w = L::body_rates(x);
  const Eigen::Vector3d v_b = R.transpose() * L::velocity(x);
  const double* q_rad = x.data() + layout.joint_q_index(0);
  const double* qd_rad_s = x.data() + layout.joint_qd_index(0);
  Kinematics k;
  kinematics_n<N>(w, v_b, q_rad, qd_rad_s, k);
  SpatialVector base;
  std::array<double, kMaxJoints> qdd;
  solve_n<N>(k, gravity_m_s2_ * R.row(2).transpose(), base_wrench, tau_N_m.data(), base, qdd.data());
  L::position(xdot) = L::velocity(x);
  L::velocity(xdot) = R * (base.tail<3>() + w.cross(v_b));
  // q' = 1/2 q (x) [0, w], the quaternion product written out.
  L::quaternion_coeffs(xdot) << -0.5 * (q.x() * w.x() + q.y() * w.y() + q.z() * w.z()),
      0.5 * (q.w() * w.x() + q.y() * w.z() - q.z() * w.y()), 0.5 * (q.w() * w.y() + q.z() * w.x() - q.x() * w.z()),
      0.5 * (q.w() * w.z() + q.x() * w.y() - q.y() * w.x());
  L::body_rates(xdot) = base.head<3>();
  for (int i = 0; i < N; ++i) {
    xdot[layout.joint_q_index(i)] = qd_rad_s[i];
    xdot[layout.joint_qd_index(i)] = qdd[static_cast<size_t>(i)];
  }
}

void Multibody::derivative(const StateLayout& layout, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const SpatialVector& base_wrench, const JointVector& tau_N_m,
                           Eigen::Ref<Eigen::VectorXd> xdot) const {
  with_joint_count(joint_count(), [&](auto N) { derivative_n<N()>(layout, x, base_wrench, tau_N_m, xdot); });
}

void Multibody::forward_dynamics(const MultibodyState& s, const SpatialVector& base_wrench, const JointVector& tau_N_m,
                                 MultibodyAcceleration& out) const {
  Kinematics k;
  out.qdd_rad_s2.resize(joint_count());
  with_joint_count(joint_count(), [&](auto N) {
    kinematics_n<N()>(s.base_rates_rad_s, s.base_velocity_m_s, s.q_rad.data(), s.qd_rad_s.data(), k);
    solve_n<N()>(k, lift_in_base(s.attitude, gravity_m_s2_), base_wrench, tau_N_m.data(), out.base, out.qdd_rad_s2.data());
  });
}

MassMatrix Multibody::mass_matrix(const JointVector& q_rad) const {
  const JointVector zero = JointVector::Zero(q_rad.size());
  Kinematics k;
  kinematics(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q_rad.data(), zero.data(), k);
  // Composite inertias, leaves first (CRBA, Featherstone Table 6.2 with the base as a 6-DoF joint); in
  // base coordinates a parent's composite is the plain sum of its children's.
  std::array<BodyInertia, kMaxJoints> Ic = k.I;
  BodyInertia Ic0 = I0_;
  const auto n = links_.size();
  for (size_t i = n; i-- > 0;) add_inertia(parent_[i] < 0 ? Ic0 : Ic[static_cast<size_t>(parent_[i])], Ic[i]);
  MassMatrix H = MassMatrix::Zero(dof(), dof());
  H.topLeftCorner<3, 3>() = matrix3(Ic0.Ibar);
  H.block<3, 3>(0, 3) = skew(Ic0.h);
  H.block<3, 3>(3, 0) = -skew(Ic0.h);
  H.block<3, 3>(3, 3) = Ic0.m * Eigen::Matrix3d::Identity();
  for (size_t i = 0; i < n; ++i) {
    const auto row = static_cast<Eigen::Index>(6 + i);
    const Spatial F = apply_inertia(Ic[i], k.s[i]);  // H's column for joint i: Ic_i s_i, projected below
    H(row, row) = dot(k.s[i], F);
    for (int j = parent_[i]; j >= 0; j = parent_[static_cast<size_t>(j)]) {
      const auto col = static_cast<Eigen::Index>(6 + j);
      H(row, col) = H(col, row) = dot(k.s[static_cast<size_t>(j)], F);
    }
    const SpatialVector column = vector6(F);
    H.block<6, 1>(0, row) = column;
    H.block<1, 6>(row, 0) = column.transpose();
  }
  return H;
}

// One pass of each algorithm over one kinematics evaluation: the RNEA bias forces and the CRBA composite
// inertias in the same backward sweep, then H [a_b; qdd] = rhs solved by blocks. The base block of H is
// the whole tree's composite rigid-body inertia Ic0, whose inverse is closed form (see below), so
// only the n x n Schur complement S = H_jj - F^T Ic0^-1 F needs a factorisation:
//   qdd = S^-1 (rhs_j - F^T Ic0^-1 rhs_b),   a_b = Ic0^-1 (rhs_b - F qdd).
// Gravity is left out of the RNEA and put back at the end: uniform gravity is the acceleration e =
// [0; -lift] of every body at once, so its generalised force is H e and it adds exactly e to the
// solution (a free-floating tree falls as a whole; the joints do not feel it). That saves carrying it
// through every link's acceleration.
// a[p], f[p] and Ic[p] are read only for p = parent_[i] < i (the constructor refuses any other order), so
// they are always filled first; GCC cannot see that through the runtime parent index of the instances for
// few joints. (Clang has no such warning and would reject the unknown name under -Werror.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <int N>
void Multibody::solve_n(Kinematics& k, const Eigen::Vector3d& lift, const SpatialVector& base_wrench,
                        const double* tau_N_m, SpatialVector& base_acceleration, double* qdd_rad_s2) const {
  constexpr auto n = static_cast<size_t>(N);
  // RNEA forward: accelerations with the base at rest (velocity products only) and each link's force.
  // The base (CoG at its origin, h = 0): f0 = v0 x* I0 v0 (v0 x p0 = 0 left out).
  const Eigen::Vector3d& w0 = k.v0.ang;
  Spatial f0{w0.cross(base_inertia_ * w0), w0.cross(base_mass_kg_ * k.v0.lin)};
  std::array<Spatial, kMaxJoints> a, f;
  for (size_t i = 0; i < n; ++i) {
    const int p = parent_[i];
    a[i] = p < 0 ? k.c[i] : a[static_cast<size_t>(p)] + k.c[i];
    f[i] = body_force(k.I[i], a[i], k.v[i]);
  }
  // Backward: RNEA forces and CRBA composite inertias, each a sum in base coordinates (k.I becomes Ic).
  std::array<BodyInertia, kMaxJoints>& Ic = k.I;
  BodyInertia Ic0 = I0_;
  JointArray<N> rhs_j;
  for (size_t i = n; i-- > 0;) {
    rhs_j[i] = tau_N_m[i] - dot(k.s[i], f[i]);
    const int p = parent_[i];
    if (p < 0) {
      f0 += f[i];
      add_inertia(Ic0, Ic[i]);
    } else {
      f[static_cast<size_t>(p)] += f[i];
      add_inertia(Ic[static_cast<size_t>(p)], Ic[i]);
    }
  }
  // F = [Ic_i s_i] (6 x n) and H_jj = s_j . F_i along each joint's path to the base.
  std::array<Spatial, kMaxJoints> F;
  JointMatrix<N> S;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < i; ++j) S[i][j] = 0.0;  // joints off each other's path
  }
  for (size_t i = 0; i < n; ++i) {
    F[i] = apply_inertia(Ic[i], k.s[i]);
    S[i][i] = dot(k.s[i], F[i]);
    for (int j = parent_[i]; j >= 0; j = parent_[static_cast<size_t>(j)]) S[i][static_cast<size_t>(j)] = dot(k.s[static_cast<size_t>(j)], F[i]);
  }
  // About the composite CoM c = h / m the tree's inertia Ic0 is block diagonal, diag(Ic, m 1), with
  // Ic = Ibar - m (|c|^2 1 - c c^T) (inverted by its adjugate); a force y at the base origin has the moment
  // y_c = y_ang - c x y_lin about c. So for forces x, y:  x^T Ic0^-1 y = x_c . Ic^-1 y_c + x_lin . y_lin / m,
  // and Ic0^-1 y = [w; (y_lin + h x w) / m] with w = Ic^-1 y_c (the two block rows of Ic0 [w; v] = y).
  const double m = Ic0.m;
  const double inverse_m = inverse_total_mass_;
  const Eigen::Vector3d c = Ic0.h * inverse_m;
  Symmetric3 Ic_com = Ic0.Ibar;
  const double mcc = m * c.squaredNorm();
  Ic_com.xx += m * c.x() * c.x() - mcc;
  Ic_com.yy += m * c.y() * c.y() - mcc;
  Ic_com.zz += m * c.z() * c.z() - mcc;
  Ic_com.xy += m * c.x() * c.y();
  Ic_com.xz += m * c.x() * c.z();
  Ic_com.yz += m * c.y() * c.z();
  const Symmetric3 Ic_com_inverse = inverse(Ic_com);
  const Spatial y = spatial(base_wrench) - f0;  // rhs_b
  const Eigen::Vector3d w_y = Ic_com_inverse * (y.ang - c.cross(y.lin));
  std::array<Eigen::Vector3d, kMaxJoints> F_c, w_F;  // F_i's moment about c, Ic^-1 of it
  for (size_t i = 0; i < n; ++i) {
    F_c[i] = F[i].ang - c.cross(F[i].lin);
    w_F[i] = Ic_com_inverse * F_c[i];
  }
  // rhs_j - F^T Ic0^-1 rhs_b and the lower triangle of S = H_jj - F^T Ic0^-1 F.
  for (size_t i = 0; i < n; ++i) {
    rhs_j[i] -= F_c[i].dot(w_y) + F[i].lin.dot(y.lin) * inverse_m;
    for (size_t j = 0; j <= i; ++j) S[i][j] -= F_c[i].dot(w_F[j]) + F[i].lin.dot(F[j].lin) * inverse_m;
  }
  ldlt_solve<N>(S, rhs_j);
  // a_b = Ic0^-1 (rhs_b - F qdd), then gravity put back.
  Eigen::Vector3d w = w_y, force = y.lin;
  for (size_t i = 0; i < n; ++i) {
    const double qdd = rhs_j[i];
    qdd_rad_s2[i] = qdd;
    w -= w_F[i] * qdd;
    force -= F[i].lin * qdd;
  }
  base_acceleration << w, (force + Ic0.h.cross(w)) * inverse_m - lift;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

void Multibody::inverse_dynamics(const MultibodyState& s, const MultibodyAcceleration& acc, SpatialVector& base_wrench,
                                 JointVector& tau_N_m, SpatialVector* arm_on_base) const {
  Kinematics k;
  kinematics(s.base_rates_rad_s, s.base_velocity_m_s, s.q_rad.data(), s.qd_rad_s.data(), k);
  // RNEA (Featherstone Table 5.1) in base coordinates: gravity as an upward acceleration of the world
  // under the base.
  Spatial a0 = spatial(acc.base);
  a0.lin += lift_in_base(s.attitude, gravity_m_s2_);
  const Spatial f0 = body_force(I0_, a0, k.v0);
  std::array<Spatial, kMaxJoints> a, f;
  const auto n = links_.size();
  for (size_t i = 0; i < n; ++i) {
    const int p = parent_[i];
    a[i] = (p < 0 ? a0 : a[static_cast<size_t>(p)]) + k.c[i] + scaled(k.s[i], acc.qdd_rad_s2[static_cast<Eigen::Index>(i)]);
    f[i] = body_force(k.I[i], a[i], k.v[i]);
  }
  tau_N_m.resize(joint_count());
  Spatial on_base{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (size_t i = n; i-- > 0;) {
    tau_N_m[static_cast<Eigen::Index>(i)] = dot(k.s[i], f[i]);
    if (parent_[i] < 0) {
      on_base += f[i];
    } else {
      f[static_cast<size_t>(parent_[i])] += f[i];
    }
  }
  base_wrench = vector6(f0 + on_base);
  if (arm_on_base != nullptr) *arm_on_base = -vector6(on_base);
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
  kinematics(s.base_rates_rad_s, s.base_velocity_m_s, s.q_rad.data(), s.qd_rad_s.data(), k);
  const Poses poses = link_poses(s);
  MultibodyMomentum out;
  const auto add_body = [&](const Eigen::Isometry3d& pose, const Spatial& v, double m, const Eigen::Vector3d& c,
                            const Eigen::Matrix3d& Ic) {
    const Eigen::Vector3d& w = v.ang;
    const Eigen::Vector3d vc = v.lin + w.cross(c);  // CoM velocity, body coordinates
    const Eigen::Matrix3d R = pose.linear();
    const Eigen::Vector3d c_world = pose * c;
    out.linear_N_s += m * (R * vc);
    out.angular_N_m_s += c_world.cross(m * (R * vc)) + R * (Ic * w);
    out.kinetic_J += 0.5 * m * vc.squaredNorm() + 0.5 * w.dot(Ic * w);
    out.potential_J += m * gravity_m_s2_ * c_world.z();
  };
  add_body(poses[0], k.v0, base_mass_kg_, Eigen::Vector3d::Zero(), base_inertia_);
  for (size_t i = 0; i < links_.size(); ++i) {
    // The link's velocity at its own origin, in scene link coordinates: C R_i^T [w; v - r_i x w].
    const Eigen::Matrix3d E = internal_[i].C * k.X[i].R.transpose();
    const Spatial& v = k.v[i];
    add_body(poses[i + 1], Spatial{E * v.ang, E * (v.lin - k.X[i].r.cross(v.ang))}, links_[i].mass_kg,
             links_[i].com_m, links_[i].inertia_kg_m2);
  }
  return out;
}

}  // namespace rotorlab
