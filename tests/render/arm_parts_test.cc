// The arm drawn from the arm section (render/arm_parts.h) sits where the dynamics put it: the end-effector
// part's frame equals the multibody tree's end effector (sim/multibody.h) at any joint angles.
#include "render/arm_parts.h"

#include <gtest/gtest.h>

#include "render/airframe_model.h"
#include "sim/arm_channels.h"
#include "sim/multibody.h"
#include "tests/sim/test_arm.h"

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

}  // namespace
}  // namespace rotorlab
