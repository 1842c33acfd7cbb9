// The arm drawn from the arm section (render/view/arm_parts.h) sits where the dynamics put it: the end-effector
// part's frame equals the multibody tree's end effector (sim/dynamics/multibody.h) at any joint angles.
#include "render/view/arm_parts.h"

#include <gtest/gtest.h>

#include "render/view/airframe_model.h"
#include "sim/dynamics/multibody.h"
#include "sim/run/arm_channels.h"
#include "tests/support/test_arm.h"

namespace rotorlab {
namespace {

TEST(ArmParts, EndEffectorPartFollowsTheDynamicsKinematics) {
  const ArmConfig arm = test::two_link_arm();
  const std::vector<PartSettings> parts = arm_parts(arm);
  ASSERT_EQ(parts.size(), 5u);  // two joints, two link meshes, the end effector
  EXPECT_EQ(parts[0].joint_column, "q_shoulder");
  EXPECT_EQ(parts[2].joint_column, "q_elbow");
  const std::vector<size_t> order = part_evaluation_order(parts);
  const Multibody tree(1.0, Eigen::Matrix3d::Identity() * 1e-2, arm_links(arm), 9.81);
  for (const auto& q : {std::pair{0.0, 0.0}, std::pair{0.7, -1.2}, std::pair{-2.0, 2.5}}) {
    std::vector<double> angles(parts.size(), 0.0);
    angles[0] = q.first;
    angles[2] = q.second;
    const std::vector<Eigen::Affine3d> frames = part_frames(parts, order, angles);
    MultibodyState s;  // base at the origin, level: body frame = world frame
    s.q_rad = JointVector(2);
    s.q_rad << q.first, q.second;
    s.qd_rad_s = JointVector::Zero(2);
    const Eigen::Vector3d expected = end_effector_m(tree, s, arm.links.back().offset_m);
    EXPECT_LT((frames[4].translation() - expected).norm(), 1e-12);
    // The link mesh runs from its joint towards the next one: its +x is the offset direction.
    const Eigen::Vector3d along = frames[1].linear() * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d joint_to_next = frames[2].translation() - frames[0].translation();
    EXPECT_LT((along - joint_to_next.normalized()).norm(), 1e-9);
  }
}

// A payload is a ball of water's density on the last link at the payload's point, joining at the row
// where payload_attached is 1: 0.15 kg of water is a ball of radius (3 m / (4 pi rho))^(1/3) = 33.0 mm.
TEST(ArmParts, PayloadIsABallSizedByItsMassAtItsPoint) {
  ArmConfig arm = test::two_link_arm();
  EXPECT_EQ(arm_parts(arm).size(), 5u);  // no payload: no part
  arm.payload.mass_kg = 0.15;
  arm.payload.offset_m = Eigen::Vector3d(0.16, 0.01, -0.02);
  arm.payload.velocity_m_s = Eigen::Vector3d(0.3, 0, 0);
  const std::vector<PartSettings> parts = arm_parts(arm);
  ASSERT_EQ(parts.size(), 6u);
  const PartSettings& p = parts.back();
  EXPECT_EQ(p.parent, "arm_elbow");
  EXPECT_EQ(p.position_m, arm.payload.offset_m);
  EXPECT_EQ(p.attach_column, "payload_attached");
  EXPECT_EQ(p.detached_velocity_m_s, arm.payload.velocity_m_s);
  EXPECT_NEAR(p.scale, 2 * 0.032961, 2e-6);  // the sphere mesh has radius 0.5
}

}  // namespace
}  // namespace rotorlab
