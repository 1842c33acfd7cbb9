#include "sim/dynamics/multibody.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "sim/dynamics/integrator.h"
#include "sim/dynamics/rigid_body.h"
#include "sim/model/model.h"
#include "tests/support/test_arm.h"

namespace rotorlab {
namespace {

using test::kTestBaseMassKg;
using test::test_base_inertia;

Multibody test_tree(double gravity_m_s2) {
  return Multibody(kTestBaseMassKg, test_base_inertia(), arm_links(test::two_link_arm()), gravity_m_s2);
}

// A state that moves every coordinate.
PlantVector moving_state(const StateLayout& layout) {
  PlantVector x = PlantVector::Zero(layout.size());
  StateLayout::position(x) = Eigen::Vector3d(0.3, -1.0, 2.0);
  StateLayout::velocity(x) = Eigen::Vector3d(0.4, -0.3, 0.2);
  StateLayout::set_quaternion(x, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized())));
  StateLayout::body_rates(x) = Eigen::Vector3d(0.8, -0.5, 1.1);
  if (layout.joint_count() == 2) {
    layout.joint_q(x) << 0.6, -1.1;
    layout.joint_qd(x) << 1.5, -2.0;
  }
  return x;
}

// With no joints the tree is the rigid body of sim/dynamics/rigid_body.h: same derivative to rounding.
TEST(Multibody, WithoutJointsIsTheRigidBody) {
  const Multibody tree(kTestBaseMassKg, test_base_inertia(), {}, 9.81);
  const RigidBody body(kTestBaseMassKg, test_base_inertia(), 9.81);
  const StateLayout layout(0, 0);
  const PlantVector x = moving_state(layout);
  const Eigen::Vector3d force(0.3, -0.2, 14.0), torque(0.01, -0.02, 0.005);
  SpatialVector wrench;
  wrench << torque, force;
  PlantVector ours = PlantVector::Zero(layout.size()), theirs = PlantVector::Zero(layout.size());
  tree.derivative(layout, x, wrench, JointVector(), ours);
  body.derivative(StateLayout::base(x), force, torque, ExternalLoad{}, StateLayout::base(theirs));
  EXPECT_LT((ours - theirs).norm(), 1e-12 * theirs.norm());
}

// H is symmetric positive definite and 1/2 nu^T H nu is the kinetic energy summed body by body.
TEST(Multibody, MassMatrixGivesTheKineticEnergy) {
  const Multibody tree = test_tree(9.81);
  const StateLayout layout(2, 0);
  const MultibodyState s = multibody_state(layout, moving_state(layout));
  const MassMatrix H = tree.mass_matrix(s.q_rad);
  EXPECT_LT((H - H.transpose()).norm(), 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff(), 0.0);
  Eigen::VectorXd nu(8);
  nu << s.base_rates_rad_s, s.base_velocity_m_s, s.qd_rad_s;
  const double kinetic_J = tree.momentum(s).kinetic_J;
  EXPECT_NEAR(0.5 * nu.dot(H * nu), kinetic_J, 1e-12 * kinetic_J);
  // The base block is the whole vehicle's mass and its inertia about the base origin.
  EXPECT_NEAR(H(3, 3), kTestBaseMassKg + 0.12 + 0.08, 1e-15);
}

// Inverse dynamics undoes forward dynamics.
TEST(Multibody, InverseDynamicsUndoesForwardDynamics) {
  const Multibody tree = test_tree(9.81);
  const StateLayout layout(2, 0);
  const MultibodyState s = multibody_state(layout, moving_state(layout));
  SpatialVector wrench;
  wrench << 0.01, -0.02, 0.03, 0.5, -0.4, 15.0;
  JointVector tau(2);
  tau << 0.05, -0.03;
  MultibodyAcceleration acc;
  tree.forward_dynamics(s, wrench, tau, acc);
  SpatialVector wrench_back;
  JointVector tau_back;
  tree.inverse_dynamics(s, acc, wrench_back, tau_back);
  EXPECT_LT((wrench_back - wrench).norm(), 1e-12);
  EXPECT_LT((tau_back - tau).norm(), 1e-12);
}

// An arm held still under a hovering vehicle pushes down on it with its weight, at its CoM.
TEST(Multibody, ArmAtRestLoadsTheBaseWithItsWeight) {
  const Multibody tree = test_tree(9.81);
  const ArmConfig arm = test::two_link_arm();
  const StateLayout layout(2, 0);
  PlantVector x = PlantVector::Zero(layout.size());
  StateLayout::set_quaternion(x, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())));
  layout.joint_q(x) << 0.5, -0.9;
  const MultibodyState s = multibody_state(layout, x);
  MultibodyAcceleration still;
  still.base.setZero();
  still.qdd_rad_s2 = JointVector::Zero(2);
  SpatialVector wrench, arm_on_base;
  JointVector tau;
  tree.inverse_dynamics(s, still, wrench, tau, &arm_on_base);
  // Worked by hand: the arm's CoM from the link poses, its weight in base coordinates.
  const Multibody::Poses poses = tree.link_poses(s);
  const double m_arm = arm.links[0].mass_kg + arm.links[1].mass_kg;
  const Eigen::Vector3d com_world =
      (arm.links[0].mass_kg * (poses[1] * arm.links[0].com_m) + arm.links[1].mass_kg * (poses[2] * arm.links[1].com_m)) / m_arm;
  const Eigen::Vector3d com_base = s.attitude.conjugate() * com_world;  // the base is at the world origin
  const Eigen::Vector3d weight_base = s.attitude.conjugate() * Eigen::Vector3d(0.0, 0.0, -m_arm * 9.81);
  EXPECT_LT((arm_on_base.tail<3>() - weight_base).norm(), 1e-12);
  EXPECT_LT((arm_on_base.head<3>() - com_base.cross(weight_base)).norm(), 1e-12);
  // The hovering wrench holds the whole vehicle: total weight, and the arm's moment.
  EXPECT_NEAR(wrench.tail<3>().norm(), (kTestBaseMassKg + m_arm) * 9.81, 1e-12);
}

// With no external forces a free tumbling vehicle whose arm is driven by its own joint motors (internal
// torques) keeps its linear and angular momentum; with gravity and no joint torques it keeps its energy.
// 10 s of RK4 at 1 ms, to 1e-9 relative.
struct Conserved {
  MultibodyMomentum start, end;
  double worst_linear = 0.0, worst_angular = 0.0, worst_energy = 0.0;
};

Conserved run_free(double gravity_m_s2, bool joint_motors) {
  const Multibody tree = test_tree(gravity_m_s2);
  const StateLayout layout(2, 0);
  PlantVector x = moving_state(layout);
  const auto energy = [](const MultibodyMomentum& m) { return m.kinetic_J + m.potential_J; };
  Conserved c;
  c.start = tree.momentum(multibody_state(layout, x));
  const double h = 1e-3;
  for (int k = 0; k < 10000; ++k) {
    JointVector tau(2);
    tau << (joint_motors ? 0.005 * std::sin(2.0 * k * h) : 0.0), (joint_motors ? -0.003 * std::cos(3.0 * k * h) : 0.0);
    const auto f = [&](double, const PlantVector& xs, PlantVector& xdot) {
      tree.derivative(layout, xs, SpatialVector::Zero(), tau, xdot);
    };
    rk4_step(f, k * h, h, x);
    StateLayout::quaternion_coeffs(x).normalize();
    const MultibodyMomentum m = tree.momentum(multibody_state(layout, x));
    c.worst_linear = std::max(c.worst_linear, (m.linear_N_s - c.start.linear_N_s).norm() / c.start.linear_N_s.norm());
    c.worst_angular = std::max(c.worst_angular, (m.angular_N_m_s - c.start.angular_N_m_s).norm() / c.start.angular_N_m_s.norm());
    c.worst_energy = std::max(c.worst_energy, std::abs(energy(m) - energy(c.start)) / std::abs(energy(c.start)));
    c.end = m;
  }
  return c;
}

TEST(Multibody, FreeFlightConservesMomentumWithInternalJointTorques) {
  const Conserved c = run_free(0.0, true);
  std::printf("relative drift over 10 s: linear %.3g, angular %.3g\n", c.worst_linear, c.worst_angular);
  EXPECT_LT(c.worst_linear, 1e-9);
  EXPECT_LT(c.worst_angular, 1e-9);
  // The motors did work: the energy changed (so the run was not trivially still).
  EXPECT_GT(std::abs(c.end.kinetic_J - c.start.kinetic_J), 1e-4 * c.start.kinetic_J);
}

TEST(Multibody, FreeFlightConservesEnergyAndVerticalAngularMomentumUnderGravity) {
  const Conserved c = run_free(9.81, false);
  std::printf("relative energy drift over 10 s: %.3g\n", c.worst_energy);
  EXPECT_LT(c.worst_energy, 1e-9);
  // Gravity has no moment about the vertical through the world origin... only when the CoM moves
  // vertically below it; the vertical component of the angular momentum about any vertical line is kept.
  EXPECT_NEAR(c.end.angular_N_m_s.z(), c.start.angular_N_m_s.z(), 1e-9 * c.start.angular_N_m_s.norm());
}

TEST(Multibody, FreeFlightWithoutTorquesConservesEverything) {
  const Conserved c = run_free(0.0, false);
  std::printf("relative drift over 10 s: linear %.3g, angular %.3g, energy %.3g\n", c.worst_linear, c.worst_angular,
              c.worst_energy);
  EXPECT_LT(c.worst_linear, 1e-9);
  EXPECT_LT(c.worst_angular, 1e-9);
  EXPECT_LT(c.worst_energy, 1e-9);
}

}  // namespace
}  // namespace rotorlab
