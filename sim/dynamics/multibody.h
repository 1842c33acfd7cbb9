#pragma once
// Multibody block: the vehicle and its arm as one floating-base tree in generalised coordinates
// (Featherstone, "Rigid Body Dynamics Algorithms", 2008, ch. 2 spatial algebra, ch. 5 RNEA, ch. 6 CRBA,
// ch. 9.3 floating bases). Spatial vectors are [angular; linear] (Featherstone's order); inside
// one evaluation every body's quantities are in base coordinates (sim/dynamics/multibody.cc says why).
//
// Coordinates: the base pose (world position of the base origin = the airframe's CoG, unit quaternion
// base -> world), the base twist in base coordinates (w body rates, v_b = R^T v the origin's velocity) and
// the joint angles q and rates qd (revolute joints, tree order: parents before children).
// Equations of motion:  H(q) [a_b; qdd] = [f_b; tau] - C(R, q, w, v_b, qd),
//   H  the (6+n)^2 joint-space inertia matrix (composite-rigid-body algorithm),
//   C  the bias forces: velocity products and every body's gravity (recursive Newton-Euler with the base
//      at zero acceleration and gravity as a fictitious upward acceleration of the world),
//   a_b the base's spatial acceleration in base coordinates: w' = a_b,ang and
//      dv/dt (world) = R (a_b,lin + w x v_b)   (the classic spatial-to-classical conversion, eq. 2.47),
//   f_b the external wrench on the base [torque about the base origin; force], base coordinates,
//   tau the joint torques. H is symmetric positive definite; it is solved by blocks (sim/dynamics/multibody.cc).
// With no joints this is exactly the Newton-Euler rigid body of sim/dynamics/rigid_body.h (tests/sim/dynamics/multibody_test.cc).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "sim/model/arm.h"
#include "sim/model/state_layout.h"

namespace rotorlab {

using SpatialVector = Eigen::Matrix<double, 6, 1>;  // [angular; linear]
constexpr int kMaxDof = 6 + kMaxJoints;
using MassMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;

// One revolute joint and the link it moves.
struct MultibodyLink {
  int parent = -1;  // -1: the base, else an earlier link
  Eigen::Matrix3d parent_from_joint = Eigen::Matrix3d::Identity();  // joint frame axes in parent coordinates
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();               // joint origin in parent coordinates
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();                  // unit axis, joint (= link) coordinates
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();                  // link coordinates
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();          // about the CoM, link axes
};

// The links of an arm section, mounted on the base (the serial chain of sim/model/arm.h).
std::vector<MultibodyLink> arm_links(const ArmConfig& arm);

// Generalised position and velocity of the tree.
struct MultibodyState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();          // base origin, world
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // base -> world
  Eigen::Vector3d base_rates_rad_s = Eigen::Vector3d::Zero();    // w, base coordinates
  Eigen::Vector3d base_velocity_m_s = Eigen::Vector3d::Zero();   // v_b = R^T v, base coordinates
  JointVector q_rad;
  JointVector qd_rad_s;
};

struct MultibodyAcceleration {
  SpatialVector base;  // a_b, base coordinates (see above)
  JointVector qdd_rad_s2;
};

// Total momentum and energy (world frame, about the world origin), for conservation checks.
struct MultibodyMomentum {
  Eigen::Vector3d linear_N_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_N_m_s = Eigen::Vector3d::Zero();
  double kinetic_J = 0.0;
  double potential_J = 0.0;  // sum m g z of every CoM
};

// The tree's coordinates read from a StateLayout vector.
MultibodyState multibody_state(const StateLayout& layout, const Eigen::Ref<const Eigen::VectorXd>& x);

class Multibody {
 public:
  Multibody(double base_mass_kg, const Eigen::Matrix3d& base_inertia_kg_m2, std::vector<MultibodyLink> links,
            double gravity_m_s2);

  Eigen::Index joint_count() const { return static_cast<Eigen::Index>(links_.size()); }
  Eigen::Index dof() const { return 6 + joint_count(); }
  const std::vector<MultibodyLink>& links() const { return links_; }
  double total_mass_kg() const;

  // Accelerations for the base wrench f_b = [torque; force] (base coordinates, about the base origin)
  // and joint torques tau.
  void forward_dynamics(const MultibodyState& s, const SpatialVector& base_wrench, const JointVector& tau_N_m,
                        MultibodyAcceleration& out) const;
  // dx/dt of the base and joint slots of a StateLayout vector (the rest, rotor speeds, is left alone):
  //   p' = v,  v' = R (a_b,lin + w x v_b),  q' = 1/2 q (x) [0, w],  w' = a_b,ang,  q_j' = qd_j,  qd_j' = qdd_j.
  // base_wrench: [torque; force] on the base, base coordinates, about the base origin.
  void derivative(const StateLayout& layout, const Eigen::Ref<const Eigen::VectorXd>& x, const SpatialVector& base_wrench,
                  const JointVector& tau_N_m, Eigen::Ref<Eigen::VectorXd> xdot) const;
  // H(q) (symmetric, (6+n)^2).
  MassMatrix mass_matrix(const JointVector& q_rad) const;
  // Inverse dynamics: the base wrench and joint torques that give accelerations `acc` at state s (gravity
  // included). `arm_on_base`, if given, receives the wrench the arm's first links exert on the base
  // (base coordinates, about the base origin): what the vehicle must cancel to keep its own motion.
  void inverse_dynamics(const MultibodyState& s, const MultibodyAcceleration& acc, SpatialVector& base_wrench,
                        JointVector& tau_N_m, SpatialVector* arm_on_base = nullptr) const;

  // World pose of each body frame: index 0 the base, 1 + i link i.
  using Poses = std::array<Eigen::Isometry3d, kMaxJoints + 1>;
  Poses link_poses(const MultibodyState& s) const;
  MultibodyMomentum momentum(const MultibodyState& s) const;

  // A symmetric 3x3 matrix as its six distinct entries (an inertia tensor): the evaluations rotate and
  // add them several times per link, and half the entries is half the work.
  struct Symmetric3 {
    double xx, yy, zz, xy, xz, yz;
  };
  // Featherstone's compact rigid-body inertia (m, h = m c, Ibar = inertia about the origin). Left
  // uninitialised, like Eigen's own types: the evaluations keep arrays of kMaxJoints of them as scratch,
  // and zeroing those on every call would cost more than using the few that are filled.
  struct Inertia {
    double m;
    Eigen::Vector3d h;
    Symmetric3 Ibar;
  };

  // A link on the base, whose axes in base coordinates are J Rz(q) with J and the origin fixed: its
  // inertia in base coordinates is a trigonometric polynomial of its joint angle, h = h0 + c h_c + s h_s,
  // Ibar = Ibar0 + c I_c + s I_s + cos(2q) I_2c + sin(2q) I_2s (c, s = cos q, sin q), which costs less than
  // turning the inertia on every evaluation (sim/dynamics/multibody.cc, inertia_on_base()).
  struct InertiaOnBase {
    Inertia constant;
    Eigen::Vector3d h_c, h_s;
    Symmetric3 I_c, I_s, I_2c, I_2s;
  };

 private:
  struct Kinematics;  // per-link poses, axes, velocities and inertias at one state, in base coordinates
  // Internally each link's frame is turned so that its joint axis is z (the link frame times C_i, with
  // C_i e_z = axis_i): a joint's rotation is then Rz(q), which mixes two columns only (Featherstone's
  // revolute-z joints, sec. 4.4). Everything the class returns is in the scene's frames.
  struct InternalLink {
    Eigen::Matrix3d C;            // internal axes in link coordinates
    Eigen::Matrix3d joint_frame;  // C_parent^T P C: the link's internal axes in its parent's are joint_frame Rz(q)
    Eigen::Vector3d origin;       // the joint origin in the parent's internal coordinates
    Eigen::Vector3d com;          // the CoM in internal coordinates
    Eigen::Matrix3d inertia_com;  // about the CoM, internal axes
  };
  static InertiaOnBase inertia_on_base(const InternalLink& in, const Inertia& I);
  // Kinematics from the base twist (base coordinates) and the joint angles and rates (joint_count() each).
  // kinematics() calls the N = joint_count() instance of kinematics_n(), derivative() and
  // forward_dynamics() those of kinematics_n() and solve_n(): with the number of joints known to the
  // compiler, the loops over links unroll and the scratch stays small.
  template <int N>
  void kinematics_n(const Eigen::Vector3d& w, const Eigen::Vector3d& v_b, const double* q_rad, const double* qd_rad_s,
                    Kinematics& k) const;
  void kinematics(const Eigen::Vector3d& w, const Eigen::Vector3d& v_b, const double* q_rad, const double* qd_rad_s,
                  Kinematics& k) const;
  // Forward dynamics at kinematics k, `lift` = R^T [0, 0, g] (gravity as an upward acceleration): the
  // base's spatial acceleration and the N joint accelerations. k's link inertias are used up as scratch
  // (they become the composite inertias).
  template <int N>
  void solve_n(Kinematics& k, const Eigen::Vector3d& lift, const SpatialVector& base_wrench, const double* tau_N_m,
               SpatialVector& base_acceleration, double* qdd_rad_s2) const;
  template <int N>
  void derivative_n(const StateLayout& layout, const Eigen::Ref<const Eigen::VectorXd>& x, const SpatialVector& base_wrench,
                    const JointVector& tau_N_m, Eigen::Ref<Eigen::VectorXd> xdot) const;

  std::vector<MultibodyLink> links_;
  std::array<int, kMaxJoints> parent_{};  // links_[i].parent, kept next to the other per-link arrays
  std::array<Inertia, kMaxJoints> I_;  // each link's, in its own (internal) coordinates
  std::array<InternalLink, kMaxJoints> internal_;
  std::array<InertiaOnBase, kMaxJoints> on_base_;  // for the links whose parent is the base
  Inertia I0_;                          // the base's
  double base_mass_kg_;
  double inverse_total_mass_;  // 1 / (base + links): the composite inertia's mass, every evaluation
  Eigen::Matrix3d base_inertia_;
  double gravity_m_s2_;
};

}  // namespace rotorlab
