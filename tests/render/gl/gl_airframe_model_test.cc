// Airframe assembly: every part lands where the airframe's geometry says, for presets and tilted layouts.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "render/view/airframe_model.h"
#include "render/view/demo_flight.h"

namespace rotorlab {
namespace {

std::vector<const PlacedPart*> parts_of(const AirframeModel& m, PartMesh mesh) {
  std::vector<const PlacedPart*> out;
  for (const auto& p : m.parts) {
    if (p.mesh == mesh) out.push_back(&p);
  }
  return out;
}

TEST(AirframeModel, QuadXArmsReachEachMotorAndPropsSitOnTheHubs) {
  const double L = 0.3;
  const Airframe a = demo_airframe("quad_x", L);
  const AirframeModel m = build_airframe_model(a);
  EXPECT_NEAR(m.scale, L / 0.25, 1e-12);
  const auto arms = parts_of(m, PartMesh::kArm);
  ASSERT_EQ(arms.size(), 4u);
  ASSERT_EQ(m.propellers.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const Rotor& r = a.rotors[i];
    // quad_x: rotor i at 45 + 90 i degrees, distance L, in the z = 0 plane.
    const double angle = M_PI / 4 + M_PI / 2 * double(i);
    EXPECT_NEAR(r.position_m.x(), L * std::cos(angle), 1e-9);
    // The arm mesh spans x in [0, 1]: its far end is just below the motor (motor 0.028 s + arm radius 0.009 s).
    const Eigen::Vector3d end = arms[i]->body_from_part * Eigen::Vector3d(1, 0, 0);
    const Eigen::Vector3d expected_end = r.position_m - Eigen::Vector3d(0, 0, (0.028 + 0.009) * m.scale);
    EXPECT_LT((end - expected_end).norm(), 1e-9);
    const Eigen::Vector3d start = arms[i]->body_from_part * Eigen::Vector3d(0, 0, 0);
    EXPECT_LT(start.head<2>().norm(), 1e-9);  // from the centre
    const PropellerPlacement& p = m.propellers[i];
    EXPECT_LT((p.body_from_hub.translation() - r.position_m).norm(), 1e-12);
    // Propeller mesh radius 0.12 m scaled to the rotor's radius: a blade tip at (0.12, 0, 0) lands r away.
    const Eigen::Vector3d tip = p.body_from_hub * Eigen::Vector3d(0.12, 0, 0);
    EXPECT_NEAR((tip - r.position_m).norm(), r.propeller_radius_m, 1e-9);
    EXPECT_EQ(p.spin, r.spin);
  }
  // Front arms (x > 0) are the coloured ones: rotors 1 (45 deg) and 4 (315 deg).
  EXPECT_GT(arms[0]->color_rgb.x(), 0.5f);
  EXPECT_LT(arms[1]->color_rgb.x(), 0.5f);
  // Furthest propeller tip: L + r.
  EXPECT_NEAR(m.radius_m, L + 0.12, 1e-9);
}

TEST(AirframeModel, TiltedRotorsPointTheirMotorsAndPropsAlongTheAxis) {
  Airframe a = demo_airframe("hexa_plus", 0.25);
  for (size_t i = 0; i < a.rotors.size(); ++i) {
    const double tilt = (i % 2 ? 1 : -1) * 0.35;  // alternating tilt about the arm direction
    const Eigen::Vector3d arm = a.rotors[i].position_m.normalized();
    a.rotors[i].axis = Eigen::AngleAxisd(tilt, arm) * Eigen::Vector3d::UnitZ();
  }
  const AirframeModel m = build_airframe_model(a);
  const auto motors = parts_of(m, PartMesh::kMotor);
  ASSERT_EQ(motors.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    const Rotor& r = a.rotors[i];
    const Eigen::Vector3d hub_axis = m.propellers[i].body_from_hub.linear() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(hub_axis.normalized().dot(r.axis), 1.0, 1e-9);
    // The motor's prop seat (z = 0.028 m in the mesh) is the hub.
    const Eigen::Vector3d seat = motors[i]->body_from_part * Eigen::Vector3d(0, 0, 0.028);
    EXPECT_LT((seat - r.position_m).norm(), 1e-9);
  }
}

TEST(AirframeModel, PropellerSpinFollowsTheDirectionSeenFromAbove) {
  // CCW seen from above: the blade at +x moves towards +y; CW: towards -y.
  const Eigen::Vector3d blade = propeller_spin_rotation(Spin::kCCW, 0.1) * Eigen::Vector3d::UnitX();
  EXPECT_GT(blade.y(), 0.09);
  const Eigen::Vector3d blade_cw = propeller_spin_rotation(Spin::kCW, 0.1) * Eigen::Vector3d::UnitX();
  EXPECT_LT(blade_cw.y(), -0.09);
}

PartSettings part(const std::string& name, const std::string& parent, const Eigen::Vector3d& p,
                  const std::string& joint = "") {
  PartSettings s;
  s.name = name;
  s.parent = parent;
  s.position_m = p;
  s.joint_column = joint;
  s.joint_axis = Eigen::Vector3d::UnitY();
  return s;
}

TEST(PartFrames, TwoLinkArmEndPointMatchesTheForwardKinematics) {
  // Link 1 hangs 0.1 m below the body on a y joint; link 2 sits 0.4 m along link 1, also on a y joint.
  const std::vector<PartSettings> parts = {part("tip", "link1", {0.4, 0, 0}, "q2"),
                                           part("link1", "", {0, 0, -0.1}, "q1")};
  const auto order = part_evaluation_order(parts);
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0], 1u);  // the parent first
  const double q1 = 0.5, q2 = -0.3;
  const auto frames = part_frames(parts, order, {q2, q1});
  // Rotation about y by q maps x to (cos q, 0, -sin q).
  const Eigen::Vector3d elbow(0.4 * std::cos(q1), 0, -0.1 - 0.4 * std::sin(q1));
  EXPECT_LT((frames[0].translation() - elbow).norm(), 1e-12);
  const Eigen::Vector3d tip_x = frames[0].linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(tip_x.x(), std::cos(q1 + q2), 1e-12);
  EXPECT_NEAR(tip_x.z(), -std::sin(q1 + q2), 1e-12);
}

TEST(PartFrames, UnknownParentsAndCyclesAreInputErrors) {
  try {
    part_evaluation_order({part("a", "nope", {0, 0, 0})});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(part_evaluation_order({part("a", "b", {0, 0, 0}), part("b", "a", {0, 0, 0})}), InputError);
  EXPECT_THROW(part_evaluation_order({part("a", "", {0, 0, 0}), part("a", "", {0, 0, 0})}), InputError);
}

}  // namespace
}  // namespace rotorlab
