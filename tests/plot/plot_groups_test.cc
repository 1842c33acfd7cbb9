// Which columns each scope group draws, in which units, and why groups are skipped.
#include "plot/plot_groups.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/plot/test_trajectory.h"

namespace rotorlab {
namespace {

TEST(PlotGroups, FullTrajectoryGivesEveryMultirotorGroup) {
  const TrajectoryTable table = testing::analytic_trajectory();
  for (const std::string& name : scope_group_names()) {
    const GroupResult g = build_scope_group(name, table, {});
    if (name == "planar") {
      EXPECT_FALSE(g.data);
      EXPECT_TRUE(scope_group_is_optional(name));
      continue;
    }
    ASSERT_TRUE(g.data) << name << ": " << g.skipped_reason;
    EXPECT_EQ(g.data->t_s.size(), table.rows());
    EXPECT_FALSE(g.data->y_label.empty());
  }
}

TEST(PlotGroups, PositionHasStatesAndDashedReferencesInTheSameColours) {
  const GroupResult g = build_scope_group("position", testing::analytic_trajectory(), {});
  ASSERT_TRUE(g.data);
  ASSERT_EQ(g.data->series.size(), 6u);
  EXPECT_EQ(g.data->series[0].label, "x");
  EXPECT_EQ(g.data->series[1].kind, LineKind::kDashed);
  EXPECT_EQ(g.data->series[1].color, g.data->series[0].color);
  EXPECT_EQ(g.data->y_label, "position [m]");
}

TEST(PlotGroups, AnglesAndRatesAreShownInDegrees) {
  TrajectoryTable table({"t", "roll", "p"});
  table.append({0.0, M_PI / 2, M_PI});
  const GroupResult att = build_scope_group("attitude", table, {});
  const GroupResult rates = build_scope_group("rates", table, {});
  ASSERT_TRUE(att.data && rates.data);
  EXPECT_NEAR(att.data->series[0].y[0], 90.0, 1e-12);
  EXPECT_NEAR(rates.data->series[0].y[0], 180.0, 1e-12);
  EXPECT_EQ(rates.data->y_label, "rate [deg/s]");
}

TEST(PlotGroups, YawTurningThroughHalfATurnStaysContinuous) {
  // A steady yaw rate of 1 rad/s from 3 rad: the log wraps at pi (t = 0.1416 s) to -pi.
  TrajectoryTable table({"t", "yaw", "yaw_ref"});
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.05 * i;
    const double yaw = std::remainder(3.0 + t, 2.0 * M_PI);  // wrapped to [-pi, pi]
    table.append({t, yaw, yaw});
  }
  const GroupResult att = build_scope_group("attitude", table, {});
  ASSERT_TRUE(att.data);
  for (const Series& s : att.data->series) {
    for (int i = 0; i <= 10; ++i) EXPECT_NEAR(s.y[i], (3.0 + 0.05 * i) * 180.0 / M_PI, 1e-9) << s.label << " " << i;
  }
}

TEST(PlotGroups, RotorsDrawRealAndCommandedWithLimits) {
  RotorLimits limits;
  limits.min_rad_s = 100.0;
  limits.max_rad_s = 900.0;
  const GroupResult g = build_scope_group("rotors", testing::analytic_trajectory(), limits);
  ASSERT_TRUE(g.data);
  EXPECT_EQ(g.data->series.size(), 8u);  // w1..w4 and w1_cmd..w4_cmd
  ASSERT_EQ(g.data->limits.size(), 2u);
  EXPECT_DOUBLE_EQ(g.data->limits[0].y, 100.0);
  EXPECT_DOUBLE_EQ(g.data->limits[1].y, 900.0);
}

TEST(PlotGroups, MissingColumnsSkipTheGroupWithTheReason) {
  const TrajectoryTable table = testing::analytic_trajectory({"vx", "vy", "vz", "w1", "w2", "w3", "w4"});
  const GroupResult v = build_scope_group("velocity", table, {});
  EXPECT_FALSE(v.data);
  EXPECT_EQ(v.skipped_reason, "no column vx, vy, vz");
  EXPECT_FALSE(build_scope_group("rotors", table, {}).data);
  // A partial group draws what is there.
  const GroupResult p = build_scope_group("position", testing::analytic_trajectory({"y", "z", "y_ref", "z_ref"}), {});
  ASSERT_TRUE(p.data);
  EXPECT_EQ(p.data->series.size(), 2u);
}

TEST(PlotGroups, UnknownGroupThrows) {
  EXPECT_THROW(build_scope_group("speedometer", testing::analytic_trajectory(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace rotorlab
