// The arm inside the plant and the run (sim/dynamics/multirotor_plant.h with an ArmConfig, sim/forces/arm_joint_forces.h,
// sim/run/arm_channels.h): a locked arm is the rigid body with the summed inertia; damping and soft limits;
// the CSV channels and the end effector against forward kinematics worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/dynamics/integrator.h"
#include "sim/dynamics/multirotor_plant.h"
#include "sim/dynamics/rigid_body.h"
#include "sim/forces/arm_joint_forces.h"
#include "sim/loader/load_scene.h"
#include "sim/run/simulator.h"
#include "tests/support/test_arm.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

// Skew-free parallel axis: inertia of a point-mass-plus-inertia about a point d away from its CoM.
Eigen::Matrix3d shifted(const Eigen::Matrix3d& I_com, double m, const Eigen::Vector3d& d) {
  return I_com + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

// An arm whose joints are held at their initial angles by very stiff soft limits moves with the vehicle as
// one rigid body: total mass, the composite CoM, and the inertia summed about it (parallel axis theorem,
// worked here from the link poses). The rotors' wrench acts at the base CoG, so about the composite CoM it
// gains the moment -c x F.
TEST(ArmPlant, LockedArmIsTheRigidBodyWithSummedInertia) {
  ArmConfig arm = test::two_link_arm();
  arm.links[0].initial_q_rad = 0.7;
  arm.links[1].initial_q_rad = -0.4;
  for (ArmLink& l : arm.links) {
    l.lower_rad = l.initial_q_rad - 1e-12;
    l.upper_rad = l.initial_q_rad + 1e-12;
  }
  arm.limit_stiffness_N_m_rad = 3e3;
  arm.limit_damping_N_m_s_rad = 2.0;
  Airframe a = test::hummingbird("quad_x");
  a.motor_time_constant_s = 0.0;  // ideal motors: the speeds stay as set
  const MultirotorPlant plant(a, World{}, {std::make_shared<ArmJointForces>()}, arm);
  InitialState init;
  init.position_m = Eigen::Vector3d(0.0, 0.0, 2.0);
  init.body_rates_rad_s = Eigen::Vector3d(0.4, -0.3, 0.6);
  init.rotor_speeds_rad_s = {480.0, 520.0, 470.0, 530.0};  // climb, roll, pitch and yaw at once
  PlantVector x = plant.initial_state(init, 0.0);
  RotorVector speeds = plant.layout().rotor_speeds(x);

  // The composite body, in base coordinates (the arm is locked: these never change).
  const MultibodyState s0 = multibody_state(plant.layout(), x);
  const Multibody::Poses poses = plant.multibody().link_poses(s0);  // base at identity attitude
  double mass = a.mass_kg;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (size_t j = 0; j < 2; ++j) {
    mass += arm.links[j].mass_kg;
    moment += arm.links[j].mass_kg * (poses[j + 1] * arm.links[j].com_m - init.position_m);
  }
  const Eigen::Vector3d c = moment / mass;
  Eigen::Matrix3d inertia = shifted(a.inertia_kg_m2, a.mass_kg, -c);
  for (size_t j = 0; j < 2; ++j) {
    const Eigen::Matrix3d R = poses[j + 1].linear();
    const Eigen::Vector3d com = poses[j + 1] * arm.links[j].com_m - init.position_m;
    inertia += shifted(R * arm.links[j].inertia_kg_m2 * R.transpose(), arm.links[j].mass_kg, com - c);
  }
  const RigidBody composite(mass, inertia, a.gravity_m_s2);
  const Wrench w = Mixer(a.rotors).wrench(speeds);
  const Eigen::Vector3d force = w.head<3>(), torque_about_com = w.tail<3>() - c.cross(w.head<3>());
  RigidBodyState cs;
  cs.position_m = init.position_m + c;
  cs.velocity_m_s = init.body_rates_rad_s.cross(c);
  cs.body_rates_rad_s = init.body_rates_rad_s;
  RigidBodyVector xc = pack(cs);

  const double h = 1e-4;
  double worst_m = 0.0, worst_rad = 0.0;
  for (int k = 0; k < 10000; ++k) {  // 1 s
    const auto f = [&](double t, const PlantVector& xs, PlantVector& xdot) { plant.derivative(t, xs, speeds, xdot); };
    rk4_step(f, k * h, h, x);
    MultirotorPlant::normalize(x);
    const auto g = [&](double, const RigidBodyVector& xs, RigidBodyVector& d) {
      composite.derivative(xs, force, torque_about_com, ExternalLoad{}, d);
    };
    rk4_step(g, k * h, h, xc);
    xc.segment<4>(StateLayout::kQuaternion).normalize();
    const Eigen::Quaterniond q = StateLayout::quaternion(xc);
    const Eigen::Vector3d base_expected = StateLayout::position(xc) - q * c;
    worst_m = std::max(worst_m, (Eigen::Vector3d(StateLayout::position(x)) - base_expected).norm());
    worst_rad = std::max(worst_rad, StateLayout::quaternion(x).angularDistance(q));
  }
  std::printf("locked arm vs rigid body over 1 s: |dp| %.3g m, attitude %.3g rad\n", worst_m, worst_rad);
  EXPECT_GT((Eigen::Vector3d(StateLayout::position(x)) - init.position_m).norm(), 0.1);  // it did fly
  EXPECT_LT(worst_m, 2e-4);
  EXPECT_LT(worst_rad, 2e-3);
}

TEST(ArmJointForces, DampingAndSoftLimits) {
  ArmConfig arm = test::two_link_arm();
  arm.links[0].lower_rad = -1.0;
  arm.links[0].upper_rad = 1.0;
  arm.links[0].damping_N_m_s_rad = 0.01;
  arm.limit_stiffness_N_m_rad = 20.0;
  arm.limit_damping_N_m_s_rad = 0.5;
  EXPECT_DOUBLE_EQ(arm_joint_torque_N_m(arm, 0, 0.5, 2.0), -0.02);                       // inside: damping only
  EXPECT_DOUBLE_EQ(arm_joint_torque_N_m(arm, 0, 1.1, 2.0), -0.02 - 20.0 * 0.1 - 0.5 * 2.0);  // above the upper
  EXPECT_DOUBLE_EQ(arm_joint_torque_N_m(arm, 0, -1.2, 0.0), 20.0 * 0.2);                 // below the lower
}

// The arm's channels follow the contract's, and at rest (arm hanging straight down under a level
// vehicle) the end effector is where the link lengths put it.
TEST(ArmRun, ChannelsAndEndEffector) {
  const Scene s = load_scene(std::string(ROTORLAB_SOURCE_DIR) + "/scenes/aerial_manipulator.yaml");
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const std::vector<std::string> contract = trajectory_columns(4);
  const std::vector<std::string>& names = r.trajectory.columns();
  ASSERT_GE(names.size(), contract.size() + 11);
  for (size_t i = 0; i < contract.size(); ++i) EXPECT_EQ(names[i], contract[i]);
  const std::vector<std::string> arm = {"q_shoulder", "dq_shoulder", "tau_shoulder", "q_shoulder_ref", "q_elbow", "dq_elbow",
                                        "tau_elbow", "q_elbow_ref", "ee_x", "ee_y", "ee_z"};
  for (size_t i = 0; i < arm.size(); ++i) EXPECT_EQ(names[contract.size() + i], arm[i]);
  // t = 0: mount 0.04 m under the CoG at 1.5 m, links of 0.20 m and 0.18 m hanging straight down.
  EXPECT_NEAR(r.trajectory.column("ee_z")[0], 1.5 - 0.04 - 0.20 - 0.18, 1e-12);
  EXPECT_NEAR(r.trajectory.column("ee_x")[0], 0.0, 1e-12);
  // Reached out (q = 15 deg, 30 deg) at t = 5 s, the end effector is ahead of the vehicle by
  // 0.20 cos 15 + 0.18 cos 45 and below the mount by 0.20 sin 15 + 0.18 sin 45 (body level to 1e-2 rad).
  const auto& t = r.trajectory.column("t");
  size_t i5 = 0;
  while (t[i5] < 5.0 - 1e-9) ++i5;
  const double c15 = std::cos(15.0 * M_PI / 180), s15 = std::sin(15.0 * M_PI / 180);
  const double c45 = std::cos(45.0 * M_PI / 180), s45 = std::sin(45.0 * M_PI / 180);
  EXPECT_NEAR(r.trajectory.column("ee_x")[i5] - r.trajectory.column("x")[i5], 0.20 * c15 + 0.18 * c45, 0.02);
  EXPECT_NEAR(r.trajectory.column("z")[i5] - 0.04 - r.trajectory.column("ee_z")[i5], 0.20 * s15 + 0.18 * s45, 0.02);
}

}  // namespace
}  // namespace rotorlab
