// Flight checks (sim/run/flight_checks.h) on tables written by hand: the first row below the floor beyond the
// tolerance, the first row farther than the limit from every anchor, and the scene's limits.
#include "sim/run/flight_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace rotorlab {
namespace {

// Rows {t, x, y, z}.
TrajectoryTable table(const std::vector<std::vector<double>>& rows) {
  TrajectoryTable t({"t", "x", "y", "z"});
  for (const auto& r : rows) t.append(r);
  return t;
}

FlightLimits floor_only() {
  FlightLimits limits;  // floor z = 0 m, tolerance 0.05 m, no anchors
  return limits;
}

TEST(FlightChecks, FirstRowBelowTheFloorBeyondTheTolerance) {
  // -0.04 m is inside the 0.05 m tolerance; -0.06 m at t = 0.3 s is the first row beyond it.
  const auto found = check_flight(table({{0.0, 0, 0, 1.0}, {0.1, 0, 0, 0.5}, {0.2, 0, 0, -0.04},
                                         {0.3, 0, 0, -0.06}, {0.4, 0, 0, -1.0}}),
                                  floor_only());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, FlightFinding::kBelowFloor);
  EXPECT_DOUBLE_EQ(found[0].t_s, 0.3);
  EXPECT_DOUBLE_EQ(found[0].value_m, -0.06);
  EXPECT_NE(found[0].message.find("t = 0.3 s: z = -0.06 m"), std::string::npos) << found[0].message;
}

TEST(FlightChecks, NoFloorNoFinding) {
  FlightLimits limits;
  limits.floor_z_m.reset();
  EXPECT_TRUE(check_flight(table({{0.0, 0, 0, -539.0}}), limits).empty());
}

TEST(FlightChecks, ARaisedFloorAndItsTolerance) {
  FlightLimits limits;
  limits.floor_z_m = 2.0;
  limits.floor_tolerance_m = 0.0;
  const auto found = check_flight(table({{0.0, 0, 0, 2.0}, {0.5, 0, 0, 1.999}}), limits);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_DOUBLE_EQ(found[0].t_s, 0.5);
}

TEST(FlightChecks, OutsideTheVolumeIsMeasuredFromTheNearestAnchor) {
  FlightLimits limits;
  limits.floor_z_m.reset();
  limits.anchors_m = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0)};
  // (110, 0, 0) is exactly 100 m from (10, 0, 0): inside. (60, 80, 0) is 100 m from the origin and
  // sqrt(50^2 + 80^2) = 94.3 m from (10, 0, 0): inside. (-90, 0, 50): sqrt(90^2 + 50^2) = 102.96 m from the
  // origin, sqrt(100^2 + 50^2) = 111.8 m from (10, 0, 0): outside, by its nearest distance 102.96 m.
  const auto found = check_flight(table({{0.0, 110, 0, 0}, {1.0, 60, 80, 0}, {2.0, -90, 0, 50}, {3.0, 500, 0, 0}}),
                                  limits);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, FlightFinding::kOutsideVolume);
  EXPECT_DOUBLE_EQ(found[0].t_s, 2.0);
  EXPECT_NEAR(found[0].value_m, std::sqrt(90.0 * 90.0 + 50.0 * 50.0), 1e-12);
}

TEST(FlightChecks, AFallReportsBothFindingsFloorFirst) {
  FlightLimits limits;
  limits.anchors_m = {Eigen::Vector3d(0, 0, 1)};
  // Falling from z = 1 m: below the floor first at t = 1 (z = -0.5), beyond 100 m at t = 3 (z = -539, 540 m).
  const auto found = check_flight(table({{0.0, 0, 0, 1.0}, {1.0, 0, 0, -0.5}, {2.0, 0, 0, -50.0}, {3.0, 0, 0, -539.0}}),
                                  limits);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].kind, FlightFinding::kBelowFloor);
  EXPECT_DOUBLE_EQ(found[0].t_s, 1.0);
  EXPECT_EQ(found[1].kind, FlightFinding::kOutsideVolume);
  EXPECT_DOUBLE_EQ(found[1].t_s, 3.0);
  EXPECT_DOUBLE_EQ(found[1].value_m, 540.0);
}

// With contact on the floor stops the vehicle, so a crash shows as a fast touchdown: the logged
// touchdown_speed (the latest touchdown's normal speed) above 2 m/s. A landing at 0.3 m/s is no finding.
TEST(FlightChecks, AFastTouchdownIsACrash) {
  TrajectoryTable t({"t", "x", "y", "z", "touchdown_speed"});
  for (const std::vector<double>& row : std::vector<std::vector<double>>{
           {0.0, 0, 0, 1.0, 0.0}, {1.0, 0, 0, 0.06, 0.3}, {2.0, 0, 0, 0.06, 0.3}, {3.0, 0, 0, 0.06, 2.5}, {4.0, 0, 0, 0.06, 2.5}}) {
    t.append(row);
  }
  FlightLimits limits;
  const auto found = check_flight(t, limits);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, FlightFinding::kCrashed);
  EXPECT_DOUBLE_EQ(found[0].t_s, 3.0);
  EXPECT_DOUBLE_EQ(found[0].value_m, 2.5);
  EXPECT_NE(found[0].message.find("crashed into a surface at t = 3 s at 2.5 m/s"), std::string::npos) << found[0].message;
  EXPECT_TRUE(check_flight(table({{0.0, 0, 0, 1.0}}), limits).empty());  // no column: no crash rule
}

// Rows {t, z, w1_cmd, w2_cmd} every 0.1 s at z = 1 m, rotor limits 800 and 1000 rad/s.
TrajectoryTable commands(const std::vector<std::vector<double>>& w) {
  TrajectoryTable t({"t", "x", "y", "z", "w1_cmd", "w2_cmd"});
  for (size_t k = 0; k < w.size(); ++k) t.append({0.1 * static_cast<double>(k), 0, 0, 1.0, w[k][0], w[k][1]});
  return t;
}
FlightLimits two_rotors() {
  FlightLimits limits;
  limits.max_rotor_speed_rad_s = {800.0, 1000.0};
  return limits;
}

TEST(FlightChecks, ARotorPinnedAtItsMaximumForHalfASecondIsSaturation) {
  // Rotor 2 sits at 1000 rad/s from t = 0.2 s to t = 0.8 s (0.6 s); rotor 1 comes within 1 rad/s of its 800.
  const auto found = check_flight(commands({{700, 900}, {799, 900}, {700, 1000}, {700, 1000}, {600, 1000}, {600, 1000},
                                            {600, 1000}, {600, 1000}, {600, 1000}, {700, 990}, {700, 900}}),
                                  two_rotors());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].kind, FlightFinding::kSaturated);
  EXPECT_NEAR(found[0].t_s, 0.2, 1e-12);
  EXPECT_NEAR(found[0].value_m, 0.6, 1e-12);
  EXPECT_NE(found[0].message.find("rotors saturated from t = 0.2 s for 0.6 s"), std::string::npos) << found[0].message;
}

TEST(FlightChecks, AShortPinOrOneBelowTheLimitIsNoSaturation) {
  // 0.4 s at rotor 1's limit (t = 0.1..0.5), then a dip, then 0.3 s more: neither stretch reaches 0.5 s.
  // Rotor 2 at 999.9 rad/s the whole time is just under its limit.
  EXPECT_TRUE(check_flight(commands({{700, 999.9}, {800, 999.9}, {800, 999.9}, {800, 999.9}, {800, 999.9}, {800, 999.9},
                                     {790, 999.9}, {800, 999.9}, {800, 999.9}, {800, 999.9}, {800, 999.9}}),
                           two_rotors())
                  .empty());
  // Either rotor at its limit counts: rotor 1 then rotor 2 take over without a gap, 0.5 s in all.
  const auto found = check_flight(commands({{700, 900}, {800, 900}, {800, 900}, {800, 1000}, {700, 1000}, {700, 1000},
                                            {700, 1000}, {700, 900}}),
                                  two_rotors());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].value_m, 0.5, 1e-12);
  FlightLimits none;  // no rotor limits (or no command columns): no saturation rule
  EXPECT_TRUE(check_flight(commands({{800, 1000}, {800, 1000}, {800, 1000}, {800, 1000}, {800, 1000}, {800, 1000},
                                     {800, 1000}}),
                           none)
                  .empty());
}

TEST(FlightChecks, SceneLimitsAnchorTheStartAndEveryWaypoint) {
  Scene scene;
  scene.initial.position_m = Eigen::Vector3d(1, 2, 3);
  Waypoint a, b;
  a.position_m = Eigen::Vector3d(0, 0, 1);
  b.t_s = 4.0;
  b.position_m = Eigen::Vector3d(5, 0, -2);
  scene.reference.waypoints = {a, b};
  const FlightLimits limits = flight_limits_for(scene);
  ASSERT_EQ(limits.anchors_m.size(), 3u);
  EXPECT_EQ(limits.anchors_m[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(limits.anchors_m[2], Eigen::Vector3d(5, 0, -2));
  ASSERT_TRUE(limits.floor_z_m.has_value());
  EXPECT_EQ(*limits.floor_z_m, 0.0);
  EXPECT_DOUBLE_EQ(limits.max_distance_m, 100.0);
  EXPECT_EQ(waypoints_below_floor(scene.reference, limits), std::vector<size_t>{1});
  EXPECT_TRUE(limits.max_rotor_speed_rad_s.empty());  // an airframe without rotors
  Rotor r;
  r.max_speed_rad_s = 838.0;
  scene.airframe.rotors = {r, r};
  EXPECT_EQ(flight_limits_for(scene).max_rotor_speed_rad_s, (std::vector<double>{838.0, 838.0}));
}

}  // namespace
}  // namespace rotorlab
