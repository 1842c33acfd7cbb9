#include "sim/model/state_layout.h"

#include <gtest/gtest.h>

#include "sim/dynamics/rigid_body.h"
#include "sim/model/model.h"

namespace rotorlab {
namespace {

TEST(StateLayout, SlotsTileTheVectorWithoutOverlap) {
  const StateLayout l(2, 6);  // a 2-joint arm on a hexarotor
  EXPECT_EQ(l.size(), 13 + 2 * 2 + 6);
  EXPECT_EQ(l.joint_q_index(0), 13);
  EXPECT_EQ(l.joint_qd_index(0), 15);
  EXPECT_EQ(l.rotor_speeds_index(), 17);
  EXPECT_EQ(l.rotor_speeds_index() + l.rotor_count(), l.size());
}

TEST(StateLayout, NamedSlotsReadWhatWasWritten) {
  const StateLayout l(2, 4);
  PlantVector x = PlantVector::Zero(l.size());
  StateLayout::position(x) = Eigen::Vector3d(1, 2, 3);
  StateLayout::velocity(x) = Eigen::Vector3d(4, 5, 6);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 2).normalized()));
  StateLayout::set_quaternion(x, q);
  StateLayout::body_rates(x) = Eigen::Vector3d(7, 8, 9);
  l.joint_q(x) = Eigen::Vector2d(0.1, 0.2);
  l.joint_qd(x) = Eigen::Vector2d(0.3, 0.4);
  l.rotor_speeds(x) = Eigen::Vector4d(400, 410, 420, 430);
  // Every number once, in the documented order.
  Eigen::VectorXd expected(l.size());
  expected << 1, 2, 3, 4, 5, 6, q.w(), q.x(), q.y(), q.z(), 7, 8, 9, 0.1, 0.2, 0.3, 0.4, 400, 410, 420, 430;
  EXPECT_EQ(Eigen::VectorXd(x), expected);
  EXPECT_TRUE(StateLayout::quaternion(x).isApprox(q, 0.0));
}

TEST(StateLayout, RigidBodyPackUsesTheBaseSlots) {
  RigidBodyState s;
  s.position_m = Eigen::Vector3d(1, 2, 3);
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  s.body_rates_rad_s = Eigen::Vector3d(0.1, 0.2, 0.3);
  const RigidBodyVector x = pack(s);
  EXPECT_EQ(StateLayout::position(x), s.position_m);
  EXPECT_TRUE(StateLayout::quaternion(x).isApprox(s.attitude, 0.0));
  EXPECT_EQ(StateLayout::body_rates(x), s.body_rates_rad_s);
}

}  // namespace
}  // namespace rotorlab
