// Which columns each scope group draws, in which units, and why groups are skipped.
#include "plot/plot_groups.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/test_trajectory.h"
#include "trajectory/trajectory_contract.h"

namespace rotorlab {
namespace {

// A table whose columns are the contract's where NAMES has a contract column and `declared` otherwise, as
// a run's schema file gives them (the arm's and the wind's channels are declared by their loggers).
TrajectoryTable declared_table(const std::vector<std::string>& names, const std::vector<Channel>& declared) {
  TrajectorySchema schema;
  for (const std::string& n : names) {
    if (const std::optional<Channel> c = contract_channel(n)) {
      schema.add(*c);
      continue;
    }
    for (const Channel& d : declared) {
      if (d.name == n) schema.add(d);
    }
  }
  return TrajectoryTable(schema);
}

// est - truth per axis, in degrees, yaw through the +-180 deg seam, and the EKF's band dashed at +-3 sigma.
TEST(PlotGroups, EstimateErrorIsTheEstimateLessTheTruthWithItsBand) {
  TrajectorySchema schema;
  schema.add({"t", "s", ChannelKind::kTime, "time"});
  for (const char* c : {"roll", "yaw", "est_roll", "est_yaw", "est_3sigma_roll"}) schema.add({c, "rad", ChannelKind::kAngle, "state"});
  TrajectoryTable table(schema);
  table.append({0.0, 0.10, 3.1, 0.11, -3.1, 0.03});
  table.append({0.01, 0.20, 0.0, 0.18, 0.01, 0.03});
  const GroupResult g = build_scope_group("estimate_error", table, {});
  ASSERT_TRUE(g.data) << g.skipped_reason;
  ASSERT_EQ(g.data->series.size(), 4u);  // e_roll, its +-3 sigma, e_yaw (no band logged)
  const double deg = 180.0 / M_PI;
  EXPECT_NEAR(g.data->series[0].y[0], 0.01 * deg, 1e-9);
  EXPECT_NEAR(g.data->series[0].y[1], -0.02 * deg, 1e-9);
  EXPECT_NEAR(g.data->series[1].y[0], 0.03 * deg, 1e-9);
  EXPECT_NEAR(g.data->series[2].y[0], -0.03 * deg, 1e-9);
  EXPECT_NEAR(g.data->series[3].y[0], (2.0 * M_PI - 6.2) * deg, 1e-9);  // -3.1 - 3.1 wrapped
  EXPECT_TRUE(scope_group_is_optional("estimate_error"));
}

TEST(PlotGroups, FullTrajectoryGivesEveryMultirotorGroup) {
  const TrajectoryTable table = testing::analytic_trajectory();
  for (const std::string& name : scope_group_names()) {
    const GroupResult g = build_scope_group(name, table, {});
    if (name == "planar" || name == "wind" || name == "position_error" || name == "contact" ||
        name == "ground_effect" || name == "arm_joints" || name == "arm_torques" ||
        name == "controller" || name == "estimate_error") {  // only some scenes log them
      EXPECT_FALSE(g.data) << name;
      EXPECT_TRUE(scope_group_is_optional(name));
      continue;
    }
    ASSERT_TRUE(g.data) << name << ": " << g.skipped_reason;
    EXPECT_EQ(g.data->t_s.size(), table.rows());
    EXPECT_FALSE(g.data->y_label.empty());
  }
}

TEST(PlotGroups, ContactDrawsTheShapesThatTouchedAndTheCommandDashed) {
  TrajectoryTable table({"t", "c_foot1_fn", "c_roller_fn", "press_force_cmd", "ge1", "ge2"});
  table.append({0.0, 0.0, 1.9, 2.0, 1.1, 1.0});
  table.append({0.1, 0.0, 2.1, 2.0, 1.2, 1.0});
  const GroupResult c = build_scope_group("contact", table, {});
  ASSERT_TRUE(c.data);
  ASSERT_EQ(c.data->series.size(), 2u);  // foot1 never touched: left out
  EXPECT_EQ(c.data->series[0].y, (std::vector<double>{1.9, 2.1}));
  EXPECT_EQ(c.data->series[1].y, (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(c.data->dashed_label, "commanded");
  EXPECT_EQ(c.data->series[0].label, "roller");  // the shape's name, not its column
  const GroupResult g = build_scope_group("ground_effect", table, {});
  ASSERT_TRUE(g.data);
  EXPECT_EQ(g.data->series.size(), 2u);
}

// The arm's columns (sim/run/arm_channels.h): each joint's angle solid against its reference dashed in the
// same colour, in degrees; the torque figure has the joints' torques and not the vehicle's tau_x.
TEST(PlotGroups, ArmJointAnglesAgainstTheirReferencesAndJointTorques) {
  const std::vector<std::string> names = {"t",       "tau_x",    "q_shoulder", "dq_shoulder", "tau_shoulder",
                                         "q_shoulder_ref", "q_elbow", "dq_elbow", "tau_elbow", "q_elbow_ref"};
  std::vector<Channel> arm;
  for (const char* j : {"shoulder", "elbow"}) {
    arm.push_back({"q_" + std::string(j), "rad", ChannelKind::kAngle, "arm"});
    arm.push_back({"dq_" + std::string(j), "rad/s", ChannelKind::kRate, "arm"});
    arm.push_back({"tau_" + std::string(j), "N m", ChannelKind::kTorque, "arm"});
    arm.push_back({"q_" + std::string(j) + "_ref", "rad", ChannelKind::kAngle, "arm"});
  }
  TrajectoryTable table = declared_table(names, arm);
  TrajectoryTable undeclared(names);  // the same CSV read without its schema file
  for (TrajectoryTable* t : {&table, &undeclared}) {
    t->append({0.0, 0.01, M_PI / 2, 0.0, 0.3, M_PI / 2, 0.0, 0.0, -0.1, M_PI / 6});
    t->append({0.1, 0.02, M_PI / 4, 1.0, 0.2, M_PI / 3, -M_PI / 2, 1.0, -0.2, M_PI / 6});
  }
  const GroupResult angles = build_scope_group("arm_joints", table, {});
  ASSERT_TRUE(angles.data) << angles.skipped_reason;
  ASSERT_EQ(angles.data->series.size(), 4u);
  EXPECT_EQ(angles.data->series[0].label, "shoulder");
  EXPECT_NEAR(angles.data->series[0].y[0], 90.0, 1e-12);
  EXPECT_NEAR(angles.data->series[0].y[1], 45.0, 1e-12);
  EXPECT_EQ(angles.data->series[1].kind, LineKind::kDashed);
  EXPECT_EQ(angles.data->series[1].color, angles.data->series[0].color);
  EXPECT_NEAR(angles.data->series[1].y[1], 60.0, 1e-12);
  EXPECT_EQ(angles.data->series[2].label, "elbow");
  EXPECT_NEAR(angles.data->series[2].y[1], -90.0, 1e-12);
  EXPECT_NE(angles.data->series[2].color, angles.data->series[0].color);
  EXPECT_EQ(angles.data->y_label, "angle [deg]");
  EXPECT_EQ(angles.data->dashed_label, "reference");
  const GroupResult torques = build_scope_group("arm_torques", table, {});
  ASSERT_TRUE(torques.data) << torques.skipped_reason;
  ASSERT_EQ(torques.data->series.size(), 2u);
  EXPECT_EQ(torques.data->series[0].y, (std::vector<double>{0.3, 0.2}));
  EXPECT_EQ(torques.data->series[1].y, (std::vector<double>{-0.1, -0.2}));
  EXPECT_EQ(torques.data->y_label, "torque [N\u00b7m]");
  // Without a schema nothing says q_shoulder is an angle: drawn as the numbers it holds, and the axis claims
  // no unit rather than degrees its values are not in.
  const GroupResult raw = build_scope_group("arm_joints", undeclared, {});
  ASSERT_TRUE(raw.data) << raw.skipped_reason;
  EXPECT_NEAR(raw.data->series[0].y[0], M_PI / 2, 1e-12);
  EXPECT_EQ(raw.data->y_label, "angle");
  // A vehicle without an arm: both groups skipped, as optional ones.
  const GroupResult none = build_scope_group("arm_joints", testing::analytic_trajectory(), {});
  EXPECT_FALSE(none.data);
  EXPECT_TRUE(scope_group_is_optional("arm_torques"));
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

TEST(PlotGroups, WindRunsAlsoShowTheWindAndThePositionError) {
  std::vector<Channel> logged;
  for (const char* c : {"wind_x", "wind_y", "wind_z"}) logged.push_back({c, "m/s", ChannelKind::kVelocity, "wind"});
  TrajectoryTable table =
      declared_table({"t", "x", "y", "z", "x_ref", "y_ref", "z_ref", "wind_x", "wind_y", "wind_z"}, logged);
  table.append({0.0, 1.0, 2.0, 3.0, 0.5, 2.5, 3.0, 4.0, 0.0, -1.0});
  table.append({0.1, 1.5, 2.0, 3.0, 0.5, 2.5, 3.5, 5.0, 0.0, -1.0});
  const GroupResult wind = build_scope_group("wind", table, {});
  ASSERT_TRUE(wind.data) << wind.skipped_reason;
  EXPECT_EQ(wind.data->y_label, "wind [m/s]");
  EXPECT_EQ(wind.data->series[0].y, std::vector<double>({4.0, 5.0}));
  const GroupResult error = build_scope_group("position_error", table, {});
  ASSERT_TRUE(error.data) << error.skipped_reason;
  ASSERT_EQ(error.data->series.size(), 3u);
  EXPECT_EQ(error.data->series[0].y, std::vector<double>({0.5, 1.0}));    // x - x_ref
  EXPECT_EQ(error.data->series[1].y, std::vector<double>({-0.5, -0.5}));  // y - y_ref
  EXPECT_EQ(error.data->series[2].y, std::vector<double>({0.0, -0.5}));   // z - z_ref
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
  const GroupResult att = build_scope_group("yaw", table, {});
  ASSERT_TRUE(att.data);
  for (const Series& s : att.data->series) {
    for (int i = 0; i <= 10; ++i) EXPECT_NEAR(s.y[i], (3.0 + 0.05 * i) * 180.0 / M_PI, 1e-9) << s.label << " " << i;
  }
}

// Four rotors (real and commanded) swinging between lo and hi rad/s.
TrajectoryTable rotor_table(double lo_rad_s, double hi_rad_s) {
  TrajectoryTable table({"t", "w1", "w2", "w3", "w4", "w1_cmd", "w2_cmd", "w3_cmd", "w4_cmd"});
  for (int i = 0; i <= 200; ++i) {
    const double u = 0.5 + 0.5 * std::sin(0.1 * i);  // 0..1
    const double w = lo_rad_s + (hi_rad_s - lo_rad_s) * u;
    table.append({0.01 * i, w, w, w, w, w, w, w, w});
  }
  return table;
}

TEST(PlotGroups, RotorsDrawRealAndCommanded) {
  const GroupResult g = build_scope_group("rotors", testing::analytic_trajectory(), {});
  ASSERT_TRUE(g.data);
  EXPECT_EQ(g.data->series.size(), 8u);  // w1..w4 and w1_cmd..w4_cmd
  EXPECT_EQ(g.data->series[1].kind, LineKind::kDashed);
}

TEST(PlotGroups, RotorAxisFitsTheDataWhenTheLimitsAreFarOff) {
  // Hovering at 380..470 rad/s with limits 0..1500: the axis is the data's, no limit line.
  RotorLimits limits;
  limits.min_rad_s = 0.0;
  limits.max_rad_s = 1500.0;
  const GroupResult g = build_scope_group("rotors", rotor_table(380.0, 470.0), limits);
  ASSERT_TRUE(g.data);
  EXPECT_TRUE(g.data->limits.empty());
  double lo = 0, hi = 0;
  scope_y_range(*g.data, &lo, &hi);
  EXPECT_GE(lo, 370.0);
  EXPECT_LE(lo, 380.0);
  EXPECT_GE(hi, 470.0);
  EXPECT_LE(hi, 480.0);
}

TEST(PlotGroups, RotorLimitIsDrawnWhenTheDataComeWithinFivePercentOfIt) {
  // Limits 100..900 rad/s: 5 % of the 800 rad/s range is 40 rad/s.
  RotorLimits limits;
  limits.min_rad_s = 100.0;
  limits.max_rad_s = 900.0;
  // Up to 870 (30 from the top) and down to 200 (100 from the bottom): only the upper limit.
  const GroupResult near_top = build_scope_group("rotors", rotor_table(200.0, 870.0), limits);
  ASSERT_TRUE(near_top.data);
  ASSERT_EQ(near_top.data->limits.size(), 1u);
  EXPECT_DOUBLE_EQ(near_top.data->limits[0].y, 900.0);
  // Down to 130 (30 from the bottom) and up to 850 (50 from the top): only the lower limit.
  const GroupResult near_bottom = build_scope_group("rotors", rotor_table(130.0, 850.0), limits);
  ASSERT_TRUE(near_bottom.data);
  ASSERT_EQ(near_bottom.data->limits.size(), 1u);
  EXPECT_DOUBLE_EQ(near_bottom.data->limits[0].y, 100.0);
  // Saturated at both: both, and the axis covers them.
  const GroupResult both = build_scope_group("rotors", rotor_table(100.0, 900.0), limits);
  ASSERT_TRUE(both.data);
  EXPECT_EQ(both.data->limits.size(), 2u);
}

TEST(PlotGroups, TorquesOfAFewMilliNewtonMetresAreShownInMilliNewtonMetres) {
  TrajectoryTable table({"t", "tau_x", "tau_y", "tau_z"});
  table.append({0.0, 2e-3, -1.5e-3, 0.0});
  table.append({1.0, -2e-3, 0.5e-3, 1e-4});
  const GroupResult g = build_scope_group("torques", table, {});
  ASSERT_TRUE(g.data);
  EXPECT_EQ(g.data->y_label, "torque [mN\u00b7m]");
  EXPECT_NEAR(g.data->series[0].y[0], 2.0, 1e-12);
  EXPECT_NEAR(g.data->series[1].y[0], -1.5, 1e-12);
  EXPECT_NEAR(g.data->series[2].y[1], 0.1, 1e-12);
  // Newton metres of a large airframe stay in N m.
  TrajectoryTable large({"t", "tau_x"});
  large.append({0.0, 3.0});
  large.append({1.0, -2.0});
  EXPECT_EQ(build_scope_group("torques", large, {}).data->y_label, "torque [N\u00b7m]");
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


TEST(PlotGroups, YawHasItsOwnAxisAndAttitudeKeepsTheTilt) {
  // Roll and pitch of a few degrees beside a yaw that turns through 3 rad: on one axis the tilt would span
  // 0.5 % of it. attitude draws roll and pitch only, yaw its own group.
  TrajectoryTable table({"t", "roll", "pitch", "yaw", "yaw_ref"});
  for (int i = 0; i <= 10; ++i) table.append({0.1 * i, 0.05 * std::sin(i), 0.03, 0.3 * i, 3.0});
  const GroupResult att = build_scope_group("attitude", table, {});
  ASSERT_TRUE(att.data);
  ASSERT_EQ(att.data->series.size(), 2u);
  EXPECT_EQ(att.data->series[0].label, "roll");
  EXPECT_EQ(att.data->series[1].label, "pitch");
  double lo = 0, hi = 0;
  scope_y_range(*att.data, &lo, &hi);
  EXPECT_LT(hi - lo, 20.0);  // roll within 2.86 deg, pitch 1.72 deg, padded by the 10 deg level span; not 170
  // A body level to 10^-4 rad is drawn flat in the middle of a 10 deg axis, not magnified.
  TrajectoryTable level({"t", "roll", "pitch"});
  for (int i = 0; i <= 10; ++i) level.append({0.1 * i, 1e-4 * std::sin(i), 0.0});
  const GroupResult flat = build_scope_group("attitude", level, {});
  ASSERT_TRUE(flat.data);
  scope_y_range(*flat.data, &lo, &hi);
  EXPECT_NEAR(hi - lo, 10.0, 1e-6 + 2e-4 * 57.3);
  EXPECT_EQ(flat.data->y_label, "tilt [deg]");
  const GroupResult yaw = build_scope_group("yaw", table, {});
  ASSERT_TRUE(yaw.data);
  ASSERT_EQ(yaw.data->series.size(), 2u);
  EXPECT_EQ(yaw.data->series[1].kind, LineKind::kDashed);
  EXPECT_EQ(yaw.data->dashed_label, "reference");
}

TEST(PlotGroups, AReferenceEqualToItsStateIsNotDrawnNorInTheLegend) {
  // x follows nothing (its reference is logged as the state itself), z has a real reference.
  TrajectoryTable table({"t", "x", "x_ref", "z", "z_ref"});
  for (int i = 0; i <= 10; ++i) table.append({0.1 * i, 0.2 * i, 0.2 * i, 1.0, 1.5});
  const GroupResult p = build_scope_group("position", table, {});
  ASSERT_TRUE(p.data);
  ASSERT_EQ(p.data->series.size(), 3u);  // x, z, z_ref
  EXPECT_EQ(p.data->series[2].kind, LineKind::kDashed);
  TrajectoryTable free_run({"t", "x", "x_ref"});
  for (int i = 0; i <= 10; ++i) free_run.append({0.1 * i, 0.2 * i, 0.2 * i});
  const GroupResult q = build_scope_group("position", free_run, {});
  ASSERT_TRUE(q.data);
  EXPECT_EQ(q.data->series.size(), 1u);  // no dashed line: the legend gets no "reference"
}

TEST(PlotGroups, ControllerGroupDrawsTheControllersOwnChannels) {
  // pd_hover's roll_d and pitch_d (group controller, angles): in degrees, on one axis; a channel of another
  // unit and one of another group are left out.
  TrajectorySchema schema;
  schema.add({"t", "s", ChannelKind::kTime, "time"});
  schema.add({"roll_d", "rad", ChannelKind::kAngle, "controller"});
  schema.add({"pitch_d", "rad", ChannelKind::kAngle, "controller"});
  schema.add({"e_W_x", "rad/s", ChannelKind::kRate, "controller"});
  schema.add({"press_force_cmd", "N", ChannelKind::kForce, "contact"});
  TrajectoryTable table(schema);
  table.append({0.0, 0.1, -0.2, 1.0, 2.0});
  table.append({0.1, 0.2, -0.1, 1.0, 2.0});
  const GroupResult g = build_scope_group("controller", table, {});
  ASSERT_TRUE(g.data) << g.skipped_reason;
  ASSERT_EQ(g.data->series.size(), 2u);
  EXPECT_EQ(g.data->series[0].label, "roll_d");
  EXPECT_NEAR(g.data->series[1].y[0], -0.2 * 180.0 / M_PI, 1e-9);
  EXPECT_EQ(g.data->y_label, "signal [deg]");
  EXPECT_FALSE(build_scope_group("controller", TrajectoryTable({"t", "x"}), {}).data);
  EXPECT_TRUE(scope_group_is_optional("controller"));
}

TEST(PlotGroups, HeightIsAPanelGroupOnly) {
  const std::vector<std::string> figures = scope_figure_group_names();
  EXPECT_EQ(std::find(figures.begin(), figures.end(), "height"), figures.end());
  const std::vector<std::string> all = scope_group_names();
  EXPECT_NE(std::find(all.begin(), all.end(), "height"), all.end());
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

double axis_span(const std::string& group, const TrajectoryTable& table, double* centre) {
  const GroupResult r = build_scope_group(group, table, {});
  EXPECT_TRUE(r.data) << group << ": " << r.skipped_reason;
  if (!r.data) return 0.0;
  double lo = 0, hi = 0;
  scope_y_range(*r.data, &lo, &hi);
  *centre = 0.5 * (lo + hi);
  return hi - lo;
}

TEST(PlotGroups, AConstantSignalIsDrawnFlatInARangeSetByItsUnit) {
  // A planar pitch held at 3 deg with 10^-6 rad of noise (what the open-loop exercise logs between its torque
  // pulses), a hover at 0.3 m, a rotor at trim and the hover thrust of 0.5 kg: each a flat line in the middle
  // of an axis no smaller than its unit's span, not a 10^-6-deg wiggle filling the panel.
  TrajectoryTable table = declared_table({"t", "theta", "z", "w1", "thrust"},
                                         {{"theta", "rad", ChannelKind::kAngle, "planar", ""}});
  const double theta_rad = 3.0 * M_PI / 180.0;
  for (int i = 0; i <= 100; ++i) {
    table.append({0.01 * i, theta_rad + 1e-6 * std::sin(i), 0.3 + 1e-7 * std::cos(i), 450.0, 0.5 * 9.81});
  }
  double centre = 0;
  EXPECT_NEAR(axis_span("planar", table, &centre), 10.0, 1e-3);
  EXPECT_NEAR(centre, 3.0, 1e-3);
  EXPECT_NEAR(axis_span("height", table, &centre), 0.1, 1e-5);  // 5 cm either side
  EXPECT_NEAR(centre, 0.3, 1e-5);
  EXPECT_NEAR(axis_span("rotors", table, &centre), 50.0, 1e-9);  // above 10 % of 450 rad/s
  EXPECT_NEAR(centre, 450.0, 1e-9);
  EXPECT_NEAR(axis_span("thrust", table, &centre), 1.0, 1e-9);  // above 10 % of 4.9 N
}

TEST(PlotGroups, ARealSwingKeepsItsOwnRange) {
  // theta swings from -10 to +10 deg: the axis is the swing padded 6 % each side, 22.4 deg, not the 10 deg
  // minimum.
  TrajectoryTable table = declared_table({"t", "theta"}, {{"theta", "rad", ChannelKind::kAngle, "planar", ""}});
  for (int i = 0; i <= 100; ++i) table.append({0.01 * i, (-10.0 + 0.2 * i) * M_PI / 180.0});
  double centre = 0;
  EXPECT_NEAR(axis_span("planar", table, &centre), 20.0 * 1.12, 1e-9);
  EXPECT_NEAR(centre, 0.0, 1e-9);
}

}  // namespace
}  // namespace rotorlab
