// MuJoCo as the oracle for the coupled vehicle + arm dynamics (sim/dynamics/multibody.h): the same vehicle and
// 2-link arm written as MJCF, driven open loop by the same body wrench and joint torques (held over each
// step), RK4 at 1 ms in both for 2 s; also the system after a payload pickup (sim/dynamics/arm_payload.h) and the
// pickup's jump. MuJoCo is an optional, test-only dependency (Debian's libmujoco-dev, installed by
// .ci/install-deps.sh): without it this test skips with a message.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/dynamics/arm_payload.h"
#include "sim/dynamics/integrator.h"
#include "sim/dynamics/multibody.h"
#include "sim/model/model.h"
#include "tests/support/test_arm.h"

#ifdef ROTORLAB_HAVE_MUJOCO
#include <mujoco/mujoco.h>

#include "tests/support/arm_mjcf.h"
#endif

namespace rotorlab {
namespace {

#ifdef ROTORLAB_HAVE_MUJOCO

// The open-loop inputs at time t: body force (N), body torque (N m) and joint torques (N m), chosen to
// move every coordinate (climb, tumble, swing both joints through large angles).
void inputs(double t, double gravity_m_s2, Eigen::Vector3d& force, Eigen::Vector3d& torque, JointVector& tau) {
  const double weight = 1.4 * gravity_m_s2;
  force = Eigen::Vector3d(0.4 * std::sin(1.3 * t), -0.3 * std::cos(2.1 * t), weight * (1.0 + 0.1 * std::sin(3.0 * t)) + 0.5);
  torque = Eigen::Vector3d(0.01 * std::sin(2.0 * t), -0.008 * std::cos(1.5 * t), 0.005 * std::sin(0.7 * t));
  tau.resize(2);
  tau << 0.03 * std::sin(2.5 * t), -0.015 * std::cos(3.1 * t);
}

// The state just after the pickup of arm.payload (sim/dynamics/arm_payload.h) from s.
MultibodyState after_pickup(const ArmConfig& arm, double gravity_m_s2, MultibodyState s) {
  const Multibody before(test::kTestBaseMassKg, test::test_base_inertia(), arm_links(arm), gravity_m_s2);
  const Multibody after(test::kTestBaseMassKg, test::test_base_inertia(), links_with_payload(arm_links(arm), arm.payload),
                        gravity_m_s2);
  attach_payload(before, after, arm.payload, s);
  return s;
}

void set_twist(const StateLayout& layout, PlantVector& x, const MultibodyState& s) {
  StateLayout::body_rates(x) = s.base_rates_rad_s;
  StateLayout::velocity(x) = s.attitude * s.base_velocity_m_s;
  layout.joint_qd(x) = s.qd_rad_s;
}

struct Deviation {
  double position_m = 0.0;
  double joint_rad = 0.0;
};

// With a payload: the system after its pickup, from the state just after the jump (sim/dynamics/arm_payload.h).
Deviation compare_with_mujoco(double gravity_m_s2, double h = 1e-3, double* acceleration_error = nullptr,
                              const ArmPayload& payload = {}) {
  ArmConfig arm = test::two_link_arm();
  arm.payload = payload;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("rotorlab_arm_" + std::to_string(::getpid()) + ".xml")).string();
  std::ofstream(path) << test::arm_mjcf(arm, test::kTestBaseMassKg, test::test_base_inertia(), gravity_m_s2, h);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  std::filesystem::remove(path);
  EXPECT_NE(m, nullptr) << error;
  if (m == nullptr) return {1e9, 1e9};
  mjData* d = mj_makeData(m);

  const Multibody body(test::kTestBaseMassKg, test::test_base_inertia(), links_with_payload(arm_links(arm), payload),
                       gravity_m_s2);
  const StateLayout layout(2, 0);
  PlantVector x = PlantVector::Zero(layout.size());
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  StateLayout::position(x) = Eigen::Vector3d(0.5, -0.2, 1.0);
  StateLayout::velocity(x) = Eigen::Vector3d(0.1, 0.2, -0.1);
  StateLayout::set_quaternion(x, q0);
  StateLayout::body_rates(x) = Eigen::Vector3d(0.15, -0.2, 0.25);
  layout.joint_q(x) << 0.4, -0.7;
  layout.joint_qd(x) << 0.5, -0.3;
  if (payload.present()) set_twist(layout, x, after_pickup(arm, gravity_m_s2, multibody_state(layout, x)));
  // MuJoCo's free joint: qpos = position, quaternion (w x y z); qvel = world linear velocity, body rates.
  for (int i = 0; i < 3; ++i) d->qpos[i] = x[i];
  for (int i = 0; i < 4; ++i) d->qpos[3 + i] = x[StateLayout::kQuaternion + i];
  d->qpos[7] = layout.joint_q(x)[0];
  d->qpos[8] = layout.joint_q(x)[1];
  for (int i = 0; i < 3; ++i) d->qvel[i] = x[StateLayout::kVelocity + i];
  for (int i = 0; i < 3; ++i) d->qvel[3 + i] = x[StateLayout::kBodyRates + i];
  d->qvel[6] = layout.joint_qd(x)[0];
  d->qvel[7] = layout.joint_qd(x)[1];

  Deviation worst;
  if (acceleration_error != nullptr) {  // d(qvel)/dt at the initial state, before any integration
    Eigen::Vector3d force, torque;
    JointVector tau;
    inputs(0.0, gravity_m_s2, force, torque, tau);
    for (int i = 0; i < 3; ++i) {
      d->ctrl[i] = force[i];
      d->ctrl[3 + i] = torque[i];
    }
    d->ctrl[6] = tau[0];
    d->ctrl[7] = tau[1];
    mj_forward(m, d);
    SpatialVector wrench;
    wrench << torque, force;
    PlantVector xdot = PlantVector::Zero(layout.size());
    body.derivative(layout, x, wrench, tau, xdot);
    Eigen::Matrix<double, 8, 1> ours, theirs;
    ours << xdot.segment<3>(StateLayout::kVelocity), xdot.segment<3>(StateLayout::kBodyRates), layout.joint_qd(xdot);
    for (int i = 0; i < 8; ++i) theirs[i] = d->qacc[i];
    *acceleration_error = (ours - theirs).norm() / theirs.norm();
  }
  const int steps = static_cast<int>(std::lround(2.0 / h));
  for (int k = 0; k < steps; ++k) {
    Eigen::Vector3d force, torque;
    JointVector tau;
    inputs(k * h, gravity_m_s2, force, torque, tau);
    for (int i = 0; i < 3; ++i) {
      d->ctrl[i] = force[i];
      d->ctrl[3 + i] = torque[i];
    }
    d->ctrl[6] = tau[0];
    d->ctrl[7] = tau[1];
    mj_step(m, d);
    SpatialVector wrench;
    wrench << torque, force;
    const auto f = [&](double, const PlantVector& xs, PlantVector& xdot) {
      body.derivative(layout, xs, wrench, tau, xdot);
    };
    rk4_step(f, k * h, h, x);
    StateLayout::quaternion_coeffs(x).normalize();
    const Eigen::Vector3d p_mj(d->qpos[0], d->qpos[1], d->qpos[2]);
    worst.position_m = std::max(worst.position_m, (Eigen::Vector3d(StateLayout::position(x)) - p_mj).norm());
    worst.joint_rad = std::max({worst.joint_rad, std::abs(layout.joint_q(x)[0] - d->qpos[7]),
                                std::abs(layout.joint_q(x)[1] - d->qpos[8])});
  }
  // The run must really have moved: a climb of metres and joint swings of a radian or so.
  EXPECT_GT((Eigen::Vector3d(d->qpos[0], d->qpos[1], d->qpos[2]) - Eigen::Vector3d(0.5, -0.2, 1.0)).norm(), 0.3);
  EXPECT_GT(std::abs(d->qpos[7] - 0.4) + std::abs(d->qpos[8] + 0.7), 0.5);
  mj_deleteData(d);
  mj_deleteModel(m);
  return worst;
}

TEST(MultibodyMujoco, MatchesMujocoWithGravity) {
  const Deviation dev = compare_with_mujoco(9.81);
  std::printf("with gravity: max |dp| = %.3g m, max |dq| = %.3g rad over 2 s\n", dev.position_m, dev.joint_rad);
  EXPECT_LE(dev.position_m, 1e-6);
  EXPECT_LE(dev.joint_rad, 1e-6);
}

// The accelerations (qacc: the world-frame base acceleration, the body angular acceleration, the joint
// accelerations) agree to rounding: the models are the same.
TEST(MultibodyMujoco, AccelerationsAgreeToRounding) {
  for (double g : {9.81, 0.0}) {
    double error = 1.0;
    compare_with_mujoco(g, 1e-3, &error);
    EXPECT_LT(error, 1e-12) << "gravity " << g;
  }
}

// What is left of the position difference is MuJoCo's RK4 on the quaternion: it turns the attitude by the
// exponential of the RK-weighted body rate, which is second order in h for a tumbling body, where
// rotorlab's RK4 on the quaternion's components is fourth order. The joint angles agree to 1e-13 rad, and
// the position difference falls as h^2 (7.2e-7 m at 1 ms, 2.9e-6 m at 2 ms, 1.8e-7 m at 0.5 ms here).
TEST(MultibodyMujoco, RemainingDifferenceIsMujocosSecondOrderAttitudeUpdate) {
  const Deviation coarse = compare_with_mujoco(9.81, 2e-3);
  const Deviation fine = compare_with_mujoco(9.81, 1e-3);
  const double ratio = coarse.position_m / fine.position_m;
  std::printf("|dp| at 2 ms / at 1 ms = %.3g (h^2: 4, h^4: 16)\n", ratio);
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 4.5);
}

TEST(MultibodyMujoco, MatchesMujocoWithoutGravity) {
  const Deviation dev = compare_with_mujoco(0.0);
  std::printf("without gravity: max |dp| = %.3g m, max |dq| = %.3g rad over 2 s\n", dev.position_m, dev.joint_rad);
  EXPECT_LE(dev.position_m, 1e-6);
  EXPECT_LE(dev.joint_rad, 1e-6);
}

// Payload pickup (sim/dynamics/arm_payload.h): the system after it, with the payload a point mass welded to the
// elbow, open loop from the state just after the jump, against MuJoCo at the same tolerances.
const ArmPayload kPayload = test::moving_payload();

TEST(MultibodyMujoco, AfterPayloadPickupMatchesMujoco) {
  ArmPayload resting = kPayload;  // picked up from a shelf
  resting.velocity_m_s.setZero();
  for (double g : {9.81, 0.0}) {
    const Deviation dev = compare_with_mujoco(g, 1e-3, nullptr, resting);
    std::printf("after pickup, g = %g: max |dp| = %.3g m, max |dq| = %.3g rad over 2 s\n", g, dev.position_m,
                dev.joint_rad);
    EXPECT_LE(dev.position_m, 1e-6);
    EXPECT_LE(dev.joint_rad, 1e-6);
  }
}

// The jump itself from MuJoCo's own mass matrices and point Jacobian (qvel: the base's world velocity, its
// body rates, the joint rates): M_after qvel+ = M_before qvel- + jacp^T m v_p, with jacp the world
// Jacobian of the payload body's origin and M_after that of the model with the welded payload.
TEST(MultibodyMujoco, PayloadJumpMatchesMujocosMassMatrices) {
  ArmConfig arm = test::two_link_arm();
  const auto load = [](const ArmConfig& a) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("rotorlab_payload_" + std::to_string(::getpid()) + ".xml")).string();
    std::ofstream(path) << test::arm_mjcf(a, test::kTestBaseMassKg, test::test_base_inertia(), 9.81, 1e-3);
    char error[1000] = "";
    mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    std::filesystem::remove(path);
    EXPECT_NE(m, nullptr) << error;
    return m;
  };
  mjModel* m0 = load(arm);
  arm.payload = kPayload;
  mjModel* m1 = load(arm);
  ASSERT_TRUE(m0 != nullptr && m1 != nullptr);
  ASSERT_EQ(m0->nv, 8);
  mjData* d0 = mj_makeData(m0);
  mjData* d1 = mj_makeData(m1);
  const MultibodyState s = test::moving_arm_state();
  const auto qvel = [](const MultibodyState& st) {
    Eigen::Matrix<double, 8, 1> v;
    v << st.attitude * st.base_velocity_m_s, st.base_rates_rad_s, st.qd_rad_s;
    return v;
  };
  for (mjData* d : {d0, d1}) {
    for (int i = 0; i < 3; ++i) d->qpos[i] = s.position_m[i];
    d->qpos[3] = s.attitude.w();
    d->qpos[4] = s.attitude.x();
    d->qpos[5] = s.attitude.y();
    d->qpos[6] = s.attitude.z();
    d->qpos[7] = s.q_rad[0];
    d->qpos[8] = s.q_rad[1];
  }
  mj_forward(m0, d0);
  mj_forward(m1, d1);
  using Square = Eigen::Matrix<double, 8, 8, Eigen::RowMajor>;
  Square M0, M1;
  mj_fullM(m0, M0.data(), d0->qM);
  mj_fullM(m1, M1.data(), d1->qM);
  const int payload_body = mj_name2id(m1, mjOBJ_BODY, "payload");
  Eigen::Matrix<double, 3, 8, Eigen::RowMajor> jacp;
  mj_jacBody(m1, d1, jacp.data(), nullptr, payload_body);
  const Eigen::Matrix<double, 8, 1> theirs =
      M1.llt().solve(M0 * qvel(s) + jacp.transpose() * (kPayload.mass_kg * kPayload.velocity_m_s));
  const Eigen::Matrix<double, 8, 1> ours = qvel(after_pickup(arm, 9.81, s));
  std::printf("jump against MuJoCo's mass matrices: relative %.2g\n", (ours - theirs).norm() / theirs.norm());
  EXPECT_LT((ours - theirs).norm(), 1e-12 * theirs.norm()) << ours.transpose() << "\n" << theirs.transpose();
  EXPECT_GT((ours - qvel(s)).norm(), 0.1);  // the jump is real
  mj_deleteData(d0);
  mj_deleteData(d1);
  mj_deleteModel(m0);
  mj_deleteModel(m1);
}

#else

TEST(MultibodyMujoco, MatchesMujoco) {
  GTEST_SKIP() << "MuJoCo not found at configure time (install libmujoco-dev, as .ci/install-deps.sh does, "
                  "and re-run cmake): the MuJoCo oracle comparison is skipped";
}

#endif

}  // namespace
}  // namespace rotorlab
