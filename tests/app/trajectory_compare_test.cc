// `rotorlab compare A.csv B.csv` against differences known in closed form: a constant offset, a constant
// yaw, rotor speeds shifted on one rotor, B logged at other times than A (linear motion interpolates
// exactly), and the exit codes through run_command_line.
#include "app/trajectory_compare.h"

#include <gtest/gtest.h>
#include "tests/support/scratch_files.h"
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/input_error.h"

namespace rotorlab {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Offsets {
  double dx_m = 0.0, dyaw_rad = 0.0, dw1_rad_s = 0.0, dt_s = 0.0;
};

// A level flight x = t (m, s) with a slow yaw turn, rows 0.01 s apart from dt_s; rotors at 400 + 10 t rad/s.
TrajectoryTable flight(const Offsets& o, int rows = 501) {
  TrajectoryTable t({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "w1", "w2", "w3", "w4"});
  for (int i = 0; i < rows; ++i) {
    const double time = o.dt_s + 0.01 * i;
    const double half_yaw = 0.5 * (0.2 * time + o.dyaw_rad);
    const double w = 400 + 10 * time;
    t.append({time, time + o.dx_m, 2.0, 1.5, std::cos(half_yaw), 0, 0, std::sin(half_yaw), w + o.dw1_rad_s, w, w, w});
  }
  return t;
}

TEST(TrajectoryCompare, IdenticalTrajectoriesDifferByZero) {
  const TrajectoryDifference d = compare_trajectories(flight({}), "A", flight({}), "B");
  EXPECT_EQ(d.samples, 501u);
  EXPECT_EQ(d.position_m.rms, 0.0);
  EXPECT_NEAR(d.attitude_deg.max, 0.0, 1e-6);
  EXPECT_EQ(d.rotor_speed_rad_s.max, 0.0);
}

TEST(TrajectoryCompare, ConstantOffsetGivesItsSizeAsRmsAndMax) {
  Offsets o;
  o.dx_m = 0.1;
  const TrajectoryDifference d = compare_trajectories(flight({}), "A", flight(o), "B");
  EXPECT_NEAR(d.position_m.rms, 0.1, 1e-12);
  EXPECT_NEAR(d.position_m.max, 0.1, 1e-12);
  EXPECT_TRUE(d.attitude_deg.compared);
  EXPECT_NEAR(d.attitude_deg.rms, 0.0, 1e-6);
}

TEST(TrajectoryCompare, ConstantYawOffsetIsItsAngleInDegrees) {
  Offsets o;
  o.dyaw_rad = 5 * kDeg;
  const TrajectoryDifference d = compare_trajectories(flight({}), "A", flight(o), "B");
  EXPECT_NEAR(d.attitude_deg.rms, 5.0, 1e-9);
  EXPECT_NEAR(d.attitude_deg.max, 5.0, 1e-9);
  EXPECT_NEAR(d.position_m.max, 0.0, 1e-12);
}

TEST(TrajectoryCompare, AttitudeAcrossPlusMinus180IsTheShortAngle) {
  // Yaw 178 deg against -178 deg: 4 deg apart, where subtracting Euler angles gives 356.
  TrajectoryTable a({"t", "x", "y", "z", "roll", "pitch", "yaw"}), b = a;
  for (int i = 0; i < 3; ++i) {
    a.append({0.1 * i, 0, 0, 1, 0, 0, 178 * kDeg});
    b.append({0.1 * i, 0, 0, 1, 0, 0, -178 * kDeg});
  }
  EXPECT_NEAR(compare_trajectories(a, "A", b, "B").attitude_deg.max, 4.0, 1e-9);
}

TEST(TrajectoryCompare, RotorSpeedRmsIsOverEveryRotorAndSample) {
  Offsets o;
  o.dw1_rad_s = 10.0;  // one rotor of four: sqrt(10^2 / 4) = 5
  const TrajectoryDifference d = compare_trajectories(flight({}), "A", flight(o), "B");
  EXPECT_NEAR(d.rotor_speed_rad_s.rms, 5.0, 1e-9);
  EXPECT_NEAR(d.rotor_speed_rad_s.max, 10.0, 1e-9);
}

TEST(TrajectoryCompare, BIsInterpolatedOntoATimesOverTheCommonSpan) {
  Offsets shifted;
  shifted.dt_s = 0.005;  // B's rows fall halfway between A's; x = t is linear, so interpolation is exact
  shifted.dx_m = 0.1;
  const TrajectoryDifference d = compare_trajectories(flight({}), "A", flight(shifted), "B");
  EXPECT_DOUBLE_EQ(d.start_s, 0.005);
  EXPECT_DOUBLE_EQ(d.end_s, 5.0);
  EXPECT_EQ(d.samples, 500u);  // A's rows 0.01 .. 5.00
  EXPECT_NEAR(d.position_m.rms, 0.1, 1e-9);
  EXPECT_NEAR(d.position_m.max, 0.1, 1e-9);
}

TEST(TrajectoryCompare, PositionOnlyFileComparesPositionOnly) {
  TrajectoryTable b({"t", "x", "y", "z"});
  for (int i = 0; i < 501; ++i) b.append({0.01 * i, 0.01 * i + 0.3, 2.0, 1.5 + 0.4});
  const TrajectoryDifference d = compare_trajectories(flight({}), "A", b, "B.csv");
  EXPECT_NEAR(d.position_m.rms, 0.5, 1e-12);  // (0.3, 0, 0.4): a 3-4-5 triangle
  EXPECT_FALSE(d.attitude_deg.compared);
  EXPECT_EQ(d.attitude_deg.not_compared_because, "B.csv has no attitude columns");
  EXPECT_FALSE(d.rotor_speed_rad_s.compared);
  TrajectoryTolerances tight;
  tight.position_m = 0.49;
  EXPECT_FALSE(within(d, tight));
  tight.position_m = 0.51;
  EXPECT_TRUE(within(d, tight));
}

TEST(TrajectoryCompare, DisjointSpansAndRotorCountsAreInputErrors) {
  Offsets late;
  late.dt_s = 10.0;
  EXPECT_THROW(compare_trajectories(flight({}), "A", flight(late), "B"), InputError);
  TrajectoryTable hexa({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "w1", "w2", "w3", "w4", "w5", "w6"});
  hexa.append({0, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1});
  hexa.append({1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1});
  try {
    compare_trajectories(flight({}), "A.csv", hexa, "B.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "rotor counts differ: A.csv has w1..w4, B.csv has w1..w6");
  }
}

std::string csv_file(const std::string& name, const TrajectoryTable& table) {
  const std::string path = test::scratch_path("trajectory_compare_" + name);
  table.write_csv(path);
  return path;
}

int compare_exit(const std::vector<std::string>& args) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  std::vector<std::string> all = {"compare"};
  all.insert(all.end(), args.begin(), args.end());
  const int code = run_command_line(all);
  ::testing::internal::GetCapturedStdout();
  ::testing::internal::GetCapturedStderr();
  return code;
}

TEST(TrajectoryCompareCommand, ExitCodesFollowTheTolerances) {
  Offsets o;
  o.dx_m = 0.1;
  const std::string a = csv_file("a.csv", flight({})), b = csv_file("b.csv", flight(o));
  EXPECT_EQ(compare_exit({a, a}), 0);
  EXPECT_EQ(compare_exit({a, b}), 1);  // 0.1 m against the default 0.05 m
  EXPECT_EQ(compare_exit({a, b, "--position-tol", "0.11"}), 0);
  EXPECT_EQ(compare_exit({a, b, "--position-tol", "0.09"}), 1);
  EXPECT_EQ(compare_exit({a, b, "--position-tol", "-1"}), 2);
  EXPECT_EQ(compare_exit({a, b, "--fraction", "0.1"}), 2);  // an image option
  EXPECT_EQ(compare_exit({a, a + ".missing.csv"}), 2);
  EXPECT_EQ(compare_exit({a, "image.png"}), 2);
}

}  // namespace
}  // namespace rotorlab
