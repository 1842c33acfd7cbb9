// NED files (PX4, MATLAB's UAV Toolbox) converted to rotorlab's z-up ENU world with an FLU body, against
// poses worked out by hand; position-only files drawn level.
#include "app/trajectory_import.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace rotorlab {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Quaterniond row_quaternion(const TrajectoryTable& t, size_t r) {
  return Eigen::Quaterniond(t.column("qw")[r], t.column("qx")[r], t.column("qy")[r], t.column("qz")[r]);
}

TEST(NedToWorld, PositionVelocityAndReferenceSwapNorthEastAndFlipDown) {
  TrajectoryTable ned({"t", "x", "y", "z", "vx", "vy", "vz", "x_ref", "y_ref", "z_ref", "battery_V"});
  ned.append({0.5, 1, 2, -3, 4, 5, 6, 7, 8, -9, 12.1});
  const TrajectoryTable w = ned_to_world(ned);
  EXPECT_EQ(w.columns(), ned.columns());  // the column names stay rotorlab's
  const std::vector<double> expected = {0.5, 2, 1, 3, 5, 4, -6, 8, 7, 9, 12.1};
  for (size_t c = 0; c < expected.size(); ++c) EXPECT_EQ(w.column(c)[0], expected[c]) << w.columns()[c];
}

TEST(NedToWorld, LevelFacingNorthIsYaw90AndFacingEastIsYaw0) {
  TrajectoryTable ned({"t", "x", "y", "z", "qw", "qx", "qy", "qz"});
  ned.append({0, 0, 0, 0, 1, 0, 0, 0});                                           // NED yaw 0: north
  ned.append({1, 0, 0, 0, std::cos(45 * kDeg), 0, 0, std::sin(45 * kDeg)});       // NED yaw 90: east
  const TrajectoryTable w = ned_to_world(ned);
  // North is world +y: a yaw of +90 deg about world z-up; east is world +x: no rotation.
  const Eigen::Quaterniond north(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(row_quaternion(w, 0).angularDistance(north), 0.0, 1e-12);
  EXPECT_NEAR(row_quaternion(w, 1).angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
}

TEST(NedToWorld, RightWingDownStaysRightWingDown) {
  // Facing east (world x), rolled 10 deg right wing down: in FLU about +x by +10 deg (left wing up).
  TrajectoryTable ned({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "roll", "pitch", "yaw", "p", "q", "r"});
  const Eigen::Quaterniond q_ned = Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitX());
  ned.append({0, 0, 0, 0, q_ned.w(), q_ned.x(), q_ned.y(), q_ned.z(), 10 * kDeg, 5 * kDeg, 90 * kDeg, 0.1, 0.2, 0.3});
  const TrajectoryTable w = ned_to_world(ned);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(row_quaternion(w, 0).angularDistance(expected), 0.0, 1e-12);
  // Euler angles: roll kept, pitch (nose up in both) negated by the axis flip, yaw = 90 deg - yaw.
  EXPECT_NEAR(w.column("roll")[0], 10 * kDeg, 1e-15);
  EXPECT_NEAR(w.column("pitch")[0], -5 * kDeg, 1e-15);
  EXPECT_NEAR(w.column("yaw")[0], 0.0, 1e-15);
  // Body rates FRD -> FLU: p kept, q and r negated.
  EXPECT_EQ(w.column("p")[0], 0.1);
  EXPECT_EQ(w.column("q")[0], -0.2);
  EXPECT_EQ(w.column("r")[0], -0.3);
}

TEST(NedToWorld, WorldYawWrapsToPlusMinus180) {
  TrajectoryTable ned({"t", "yaw", "yaw_ref"});
  ned.append({0, -135 * kDeg, 180 * kDeg});  // south-west; south
  const TrajectoryTable w = ned_to_world(ned);
  EXPECT_NEAR(w.column("yaw")[0], -135 * kDeg, 1e-12);  // 90 + 135 = 225 deg = -135 deg
  EXPECT_NEAR(w.column("yaw_ref")[0], -90 * kDeg, 1e-12);
}

TEST(LevelAttitude, PositionOnlyGetsTheIdentityQuaternion) {
  TrajectoryTable p({"t", "x", "y", "z"});
  p.append({0, 1, 2, 3});
  EXPECT_TRUE(lacks_attitude(p));
  const TrajectoryTable level = with_level_attitude(p);
  EXPECT_FALSE(lacks_attitude(level));
  EXPECT_EQ(level.columns(), (std::vector<std::string>{"t", "x", "y", "z", "qw", "qx", "qy", "qz"}));
  EXPECT_EQ(level.column("qw")[0], 1.0);
  EXPECT_EQ(level.column("qz")[0], 0.0);
  EXPECT_EQ(level.column("z")[0], 3.0);
}

}  // namespace
}  // namespace rotorlab
