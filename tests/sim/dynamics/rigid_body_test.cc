#include "sim/dynamics/rigid_body.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/dynamics/integrator.h"

namespace rotorlab {
namespace {

TEST(RigidBody, FreeFall) {
  const RigidBody body(0.5, Eigen::Matrix3d::Identity() * 1e-3, 9.81);
  RigidBodyState s0;
  s0.position_m = Eigen::Vector3d(1.0, 2.0, 100.0);
  RigidBodyVector x = pack(s0);
  const auto f = [&](double, const RigidBodyVector& xs, RigidBodyVector& d) {
    body.derivative(xs, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ExternalLoad{}, d);
  };
  for (int k = 0; k < 2000; ++k) rk4_step(f, k * 1e-3, 1e-3, x);
  const double t = 2.0;
  EXPECT_NEAR(x[2], 100.0 - 0.5 * 9.81 * t * t, 1e-9);
  EXPECT_NEAR(x[5], -9.81 * t, 1e-9);
  EXPECT_NEAR(x[0], 1.0, 1e-12);
}

TEST(RigidBody, BodyForceIsRotatedToWorld) {
  // Pitched +90 degrees about y: body z points along world +x.
  const RigidBody body(2.0, Eigen::Matrix3d::Identity(), 0.0);
  RigidBodyState s;
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  RigidBodyVector d = RigidBodyVector::Zero();
  body.derivative(pack(s), Eigen::Vector3d(0, 0, 4.0), Eigen::Vector3d::Zero(), ExternalLoad{}, d);
  EXPECT_NEAR(d[3], 2.0, 1e-12);
  EXPECT_NEAR(d[5], 0.0, 1e-12);
}

TEST(RigidBody, ExternalLoadAddsForceAndTorque) {
  const Eigen::Matrix3d j = Eigen::Vector3d(1.0, 2.0, 4.0).asDiagonal();
  const RigidBody body(2.0, j, 9.81);
  ExternalLoad load;
  load.force_world_N = Eigen::Vector3d(0, 0, 2.0 * 9.81);  // cancels gravity
  load.torque_body_N_m = Eigen::Vector3d(0, 0, 2.0);
  RigidBodyVector d = RigidBodyVector::Zero();
  body.derivative(pack(RigidBodyState{}), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), load, d);
  EXPECT_NEAR(d[5], 0.0, 1e-12);
  EXPECT_NEAR(d[12], 0.5, 1e-12);
}

TEST(RigidBody, TorqueFreeAsymmetricBodyConservesEnergyAndMomentum) {
  const Eigen::Matrix3d j = Eigen::Vector3d(3.65e-3, 5.0e-3, 7.03e-3).asDiagonal();
  const RigidBody body(0.5, j, 0.0);
  RigidBodyState s;
  s.body_rates_rad_s = Eigen::Vector3d(1.0, 0.5, -0.8);  // tumbling about no principal axis
  RigidBodyVector x = pack(s);
  const double e0 = rotational_energy_J(j, s.body_rates_rad_s);
  const double l0 = (j * s.body_rates_rad_s).norm();
  const Eigen::Vector3d l_world0 = j * s.body_rates_rad_s;  // attitude is identity at t = 0
  const auto f = [&](double, const RigidBodyVector& xs, RigidBodyVector& d) {
    body.derivative(xs, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ExternalLoad{}, d);
  };
  for (int k = 0; k < 10000; ++k) {  // 10 s at 1 ms
    rk4_step(f, k * 1e-3, 1e-3, x);
    x.segment<4>(6).normalize();
  }
  const Eigen::Vector3d w = x.segment<3>(10);
  EXPECT_LT(std::abs(rotational_energy_J(j, w) - e0) / e0, 1e-8);
  EXPECT_LT(std::abs((j * w).norm() - l0) / l0, 1e-8);
  // The world-frame angular momentum vector stays put as well (checks the attitude kinematics).
  const Eigen::Quaterniond q(x[6], x[7], x[8], x[9]);
  EXPECT_LT((q * (j * w) - l_world0).norm() / l0, 1e-6);
}

TEST(RigidBody, RollPitchYawRoundTrip) {
  const Eigen::Vector3d rpy(0.3, -0.7, 2.5);
  const Eigen::Quaterniond q = quaternion_from_roll_pitch_yaw(rpy);
  EXPECT_TRUE(roll_pitch_yaw(q).isApprox(rpy, 1e-12));
  // Pure yaw of 90 degrees maps body x to world y.
  const Eigen::Quaterniond yaw = quaternion_from_roll_pitch_yaw(Eigen::Vector3d(0, 0, M_PI / 2));
  EXPECT_TRUE((yaw * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

}  // namespace
}  // namespace rotorlab
