#include "sim/reference/reference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

using test::waypoint;

ReferenceConfig config(Interpolation kind) {
  ReferenceConfig c;
  c.interpolation = kind;
  c.waypoints = {waypoint(0.0, 0, 0, 1), waypoint(2.0, 4, -2, 3, 1.0), waypoint(5.0, 4, -2, 0, 0.0)};
  return c;
}

TEST(Reference, StepHoldsEachWaypointFromItsTime) {
  const Reference r(config(Interpolation::kStep));
  EXPECT_EQ(r.at(1.999).position_m, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(r.at(2.0).position_m, Eigen::Vector3d(4, -2, 3));
  EXPECT_EQ(r.at(2.0).velocity_m_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.at(100.0).position_m, Eigen::Vector3d(4, -2, 0));
  EXPECT_EQ(r.at(-1.0).position_m, Eigen::Vector3d(0, 0, 1));
  EXPECT_DOUBLE_EQ(r.at(3.0).yaw_rad, 1.0);
}

TEST(Reference, LinearHasConstantVelocity) {
  const Reference r(config(Interpolation::kLinear));
  const ReferenceSample s = r.at(1.0);
  EXPECT_TRUE(s.position_m.isApprox(Eigen::Vector3d(2, -1, 2)));
  EXPECT_TRUE(s.velocity_m_s.isApprox(Eigen::Vector3d(2, -1, 1)));
  EXPECT_NEAR(s.yaw_rate_rad_s, 0.5, 1e-12);
  EXPECT_NEAR(r.at(3.5).velocity_m_s.z(), -1.0, 1e-12);
}

TEST(Reference, MinimumJerkBoundaryConditions) {
  const Reference r(config(Interpolation::kMinimumJerk));
  for (const double t : {0.0, 2.0}) {
    const ReferenceSample s = r.at(t);
    EXPECT_NEAR(s.velocity_m_s.norm(), 0.0, 1e-12) << t;
    EXPECT_NEAR(s.acceleration_m_s2.norm(), 0.0, 1e-12) << t;
  }
  EXPECT_TRUE(r.at(2.0).position_m.isApprox(Eigen::Vector3d(4, -2, 3)));
  EXPECT_TRUE(r.at(1e-9 + 2.0 - 1e-9).position_m.isApprox(Eigen::Vector3d(4, -2, 3), 1e-9));
  // Midpoint: half way, peak speed 15/8 * distance / T, zero acceleration.
  const ReferenceSample mid = r.at(1.0);
  EXPECT_TRUE(mid.position_m.isApprox(Eigen::Vector3d(2, -1, 2), 1e-12));
  EXPECT_NEAR(mid.velocity_m_s.x(), 15.0 / 8.0 * 4.0 / 2.0, 1e-12);
  EXPECT_NEAR(mid.acceleration_m_s2.norm(), 0.0, 1e-12);
  // Just before the segment end the position approaches the waypoint with zero slope.
  EXPECT_NEAR(r.at(1.999999).velocity_m_s.x(), 0.0, 1e-6);
  // Acceleration is the derivative of velocity (central difference).
  const double e = 1e-6;
  EXPECT_NEAR((r.at(0.7 + e).velocity_m_s.x() - r.at(0.7 - e).velocity_m_s.x()) / (2 * e),
              r.at(0.7).acceleration_m_s2.x(), 1e-5);
}

TEST(Reference, MinimumJerkJerkAndSnap) {
  const Reference r(config(Interpolation::kMinimumJerk));
  // s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5: third derivative 60 and fourth -360 at tau = 0, over T = 2 s and
  // dp = (4, -2, 2).
  EXPECT_TRUE(r.at(0.0).jerk_m_s3.isApprox(60.0 / 8.0 * Eigen::Vector3d(4, -2, 2), 1e-12));
  EXPECT_TRUE(r.at(0.0).snap_m_s4.isApprox(-360.0 / 16.0 * Eigen::Vector3d(4, -2, 2), 1e-12));
  // Each is the derivative of the one before (central differences), yaw acceleration of yaw rate.
  const double e = 1e-6, t = 0.7;
  EXPECT_NEAR((r.at(t + e).acceleration_m_s2.x() - r.at(t - e).acceleration_m_s2.x()) / (2 * e), r.at(t).jerk_m_s3.x(), 1e-5);
  EXPECT_NEAR((r.at(t + e).jerk_m_s3.y() - r.at(t - e).jerk_m_s3.y()) / (2 * e), r.at(t).snap_m_s4.y(), 1e-4);
  EXPECT_NEAR((r.at(t + e).yaw_rate_rad_s - r.at(t - e).yaw_rate_rad_s) / (2 * e), r.at(t).yaw_acceleration_rad_s2, 1e-5);
  // Step and linear references have none.
  EXPECT_EQ(Reference(config(Interpolation::kLinear)).at(t).jerk_m_s3, Eigen::Vector3d::Zero());
}

TEST(Reference, YawGoesTheShortWayRound) {
  ReferenceConfig c;
  c.interpolation = Interpolation::kLinear;
  c.waypoints = {waypoint(0.0, 0, 0, 0, 3.0), waypoint(1.0, 0, 0, 0, -3.0)};
  const Reference r(c);
  // From 3.0 to -3.0 the short way is +0.283 rad through pi, not -6 rad.
  const double step = 2.0 * M_PI - 6.0;
  EXPECT_NEAR(r.at(0.5).yaw_rate_rad_s, step, 1e-12);
  const double mid = r.at(0.5).yaw_rad;
  EXPECT_NEAR(std::abs(mid), M_PI, 0.2);
  EXPECT_NEAR(r.at(1.0).yaw_rad, -3.0, 1e-12);
  EXPECT_NEAR(r.at(0.75).yaw_rad, wrap_angle_rad(3.0 + 0.75 * step), 1e-12);
}

TEST(Reference, WrapAngle) {
  EXPECT_NEAR(wrap_angle_rad(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(7.0), 7.0 - 2 * M_PI, 1e-12);
}

}  // namespace
}  // namespace rotorlab
