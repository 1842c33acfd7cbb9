// Arm controller and joint references (sim/control/arm_controller.h, sim/reference/arm_reference.h): gravity torque worked
// by hand, PID tracking and its torque limit, minimum-jerk profile values, and what compensate_arm buys
// in the shipped scenes.
#include "sim/control/arm_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/dynamics/integrator.h"
#include "sim/loader/load_scene.h"
#include "sim/run/simulator.h"

namespace rotorlab {
namespace {

// One link of mass m, CoM at 0.1 m along its x, pitching about y, mounted at the CoG.
ArmConfig one_link() {
  ArmConfig arm;
  ArmLink l;
  l.name = "shoulder";
  l.mass_kg = 0.2;
  l.com_m = Eigen::Vector3d(0.1, 0.0, 0.0);
  l.inertia_kg_m2 = Eigen::Vector3d(1e-5, 2e-4, 2e-4).asDiagonal();
  l.offset_m = Eigen::Vector3d(0.2, 0.0, 0.0);
  arm.links = {l};
  return arm;
}

TEST(ArmController, GravityTorqueIsTheWeightTimesTheLever) {
  const ArmConfig arm = one_link();
  const Multibody tree(0.5, Eigen::Matrix3d::Identity() * 1e-2, arm_links(arm), 9.81);
  const ArmController c(ArmControllerConfig{}, tree);
  MultibodyState s;
  s.q_rad = JointVector::Constant(1, 0.0);  // horizontal: lever 0.1 m; +q about +y turns x down
  s.qd_rad_s = JointVector::Zero(1);
  // Holding it up needs a torque about -y... i.e. tau = -m g l (the joint axis is +y, gravity pulls the
  // CoM down, which is +q).
  EXPECT_NEAR(c.gravity_torque_N_m(s)[0], -0.2 * 9.81 * 0.1, 1e-12);
  s.q_rad[0] = M_PI / 3;  // 60 degrees down: lever 0.1 cos 60
  EXPECT_NEAR(c.gravity_torque_N_m(s)[0], -0.2 * 9.81 * 0.1 * 0.5, 1e-12);
  // A vehicle rolled 90 degrees about x puts the joint axis vertical: no gravity torque.
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(c.gravity_torque_N_m(s)[0], 0.0, 1e-12);
}

TEST(ArmController, TorqueLimitAndPid) {
  const ArmConfig arm = one_link();
  const Multibody tree(0.5, Eigen::Matrix3d::Identity() * 1e-2, arm_links(arm), 9.81);
  ArmControllerConfig cfg;
  cfg.kp_N_m_rad = 2.0;
  cfg.kd_N_m_s_rad = 0.1;
  cfg.ki_N_m_rad_s = 1.0;
  cfg.torque_limit_N_m = 0.5;
  cfg.gravity_compensation = false;
  const ArmController c(cfg, tree);
  MultibodyState s;
  s.q_rad = JointVector::Constant(1, 0.0);
  s.qd_rad_s = JointVector::Constant(1, 0.5);
  ArmReferenceSample ref;
  ref.q_rad = JointVector::Constant(1, 0.1);
  ref.qd_rad_s = JointVector::Zero(1);
  ref.qdd_rad_s2 = JointVector::Zero(1);
  JointVector integral = JointVector::Constant(1, 0.02);
  // kp e + kd de + ki int = 0.2 - 0.05 + 0.02; the integral then grows by e dt.
  EXPECT_NEAR(c.update(s, ref, 0.01, integral)[0], 0.2 - 0.05 + 0.02, 1e-12);
  EXPECT_NEAR(integral[0], 0.02 + 0.1 * 0.01, 1e-15);
  ref.q_rad[0] = 3.0;  // far away: saturates, and the integral stops growing
  EXPECT_DOUBLE_EQ(c.update(s, ref, 0.01, integral)[0], 0.5);
  EXPECT_NEAR(integral[0], 0.021, 1e-15);
}

TEST(ArmReference, MinimumJerkProfile) {
  ArmReferenceConfig cfg;
  cfg.interpolation = Interpolation::kMinimumJerk;
  cfg.waypoints = {{1.0, {0.0, 1.0}}, {3.0, {1.0, -1.0}}};
  const ArmReference ref(cfg, JointVector::Zero(2));
  // Halfway (tau = 1/2): s = 1/2, s' = 30/16 / T, s'' = 0; T = 2 s.
  const ArmReferenceSample mid = ref.at(2.0);
  EXPECT_NEAR(mid.q_rad[0], 0.5, 1e-15);
  EXPECT_NEAR(mid.q_rad[1], 0.0, 1e-15);
  EXPECT_NEAR(mid.qd_rad_s[0], 30.0 / 16.0 / 2.0, 1e-12);
  EXPECT_NEAR(mid.qdd_rad_s2[0], 0.0, 1e-12);
  // tau = 1/4: s = 10/64 - 15/256 + 6/1024 = 0.103515625; s'' = 60 tau (1 - 3 tau + 2 tau^2) / T^2.
  EXPECT_NEAR(ref.at(1.5).q_rad[0], 0.103515625, 1e-15);
  EXPECT_NEAR(ref.at(1.5).qdd_rad_s2[0], 60 * 0.25 * (1 - 0.75 + 0.125) / 4.0, 1e-12);
  EXPECT_EQ(ref.at(0.0).q_rad[1], 1.0);   // before the first: held
  EXPECT_EQ(ref.at(9.0).q_rad[1], -1.0);  // after the last: held
}

// The shipped pair: with compensate_arm the vehicle's peak position error is at least 10x smaller, and
// the arm tracks its reference in both (the arm controller is the same).
double peak_error_m(const TrajectoryTable& t) {
  double peak = 0.0;
  for (size_t i = 0; i < t.rows(); ++i) {
    const Eigen::Vector3d e(t.column("x")[i] - t.column("x_ref")[i], t.column("y")[i] - t.column("y_ref")[i],
                            t.column("z")[i] - t.column("z_ref")[i]);
    peak = std::max(peak, e.norm());
  }
  return peak;
}

TEST(ArmScenes, CompensationCutsThePeakPositionError) {
  const auto run = [](const std::string& name) {
    const SimulationResult r = simulate(load_scene(std::string(ROTORLAB_SOURCE_DIR) + "/scenes/" + name));
    EXPECT_FALSE(r.diverged) << r.message;
    return r.trajectory;
  };
  const TrajectoryTable plain = run("aerial_manipulator.yaml");
  const TrajectoryTable compensated = run("aerial_manipulator_compensated.yaml");
  const double e_plain = peak_error_m(plain), e_comp = peak_error_m(compensated);
  std::printf("peak position error: decoupled %.3f m, compensated %.3f m\n", e_plain, e_comp);
  EXPECT_GT(e_plain, 10.0 * e_comp);
  for (const TrajectoryTable* t : {&plain, &compensated}) {
    for (size_t i = 0; i < t->rows(); ++i) {  // within 3 degrees of the minimum-jerk reference throughout
      ASSERT_LT(std::abs(t->column("q_shoulder")[i] - t->column("q_shoulder_ref")[i]), 3.0 * M_PI / 180) << i;
      ASSERT_LT(std::abs(t->column("q_elbow")[i] - t->column("q_elbow_ref")[i]), 3.0 * M_PI / 180) << i;
    }
  }
}

}  // namespace
}  // namespace rotorlab
