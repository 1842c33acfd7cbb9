#include "trajectory/trajectory_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/input_error.h"

namespace rotorlab {
namespace {

const std::string kData = std::string(ROTORLAB_SOURCE_DIR) + "/tests/render/data/";

TrajectoryTable quaternion_table(const std::vector<std::vector<double>>& rows) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz"});
  for (const auto& r : rows) table.append(r);
  return table;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectorySampler, PositionIsLinearOverIrregularSteps) {
  // Rows at t = 0, 0.1, 0.35, 1.0 with x = 0, 1, 2, 3.
  const TrajectorySampler s(quaternion_table({{0, 0, 0, 0, 1, 0, 0, 0},
                                              {0.1, 1, 0, 0, 1, 0, 0, 0},
                                              {0.35, 2, 0, -1, 1, 0, 0, 0},
                                              {1.0, 3, 0, 0, 1, 0, 0, 0}}),
                            "mem");
  // t = 0.2 is 0.1/0.25 = 40 % of the way from row 2 to row 3: x = 1.4, z = -0.4.
  EXPECT_NEAR(s.at(0.2).position_m.x(), 1.4, 1e-12);
  EXPECT_NEAR(s.at(0.2).position_m.z(), -0.4, 1e-12);
  // t = 0.675 is half way from 0.35 to 1.0: x = 2.5, z = -0.5.
  EXPECT_NEAR(s.at(0.675).position_m.x(), 2.5, 1e-12);
  EXPECT_NEAR(s.at(0.675).position_m.z(), -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.at(0.1).position_m.x(), 1.0);  // exactly on a row
  EXPECT_DOUBLE_EQ(s.start_s(), 0.0);
  EXPECT_DOUBLE_EQ(s.end_s(), 1.0);
}

TEST(TrajectorySampler, ClampsOutsideTheFlight) {
  const TrajectorySampler s(quaternion_table({{1, 5, 0, 0, 1, 0, 0, 0}, {2, 7, 0, 0, 1, 0, 0, 0}}), "mem");
  EXPECT_DOUBLE_EQ(s.at(-3).position_m.x(), 5.0);
  EXPECT_DOUBLE_EQ(s.at(10).position_m.x(), 7.0);
  EXPECT_DOUBLE_EQ(s.at(10).t_s, 2.0);
}

TEST(TrajectorySampler, SlerpMidpointOfAQuarterTurn) {
  // 0 -> 90 deg about z. Half way: 45 deg about z, q = (cos 22.5, 0, 0, sin 22.5).
  const double h = std::sqrt(0.5);
  const TrajectorySampler s(quaternion_table({{0, 0, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, h, 0, 0, h}}), "mem");
  const Eigen::Quaterniond q = s.at(0.5).attitude;
  const double c = std::cos(M_PI / 8), sn = std::sin(M_PI / 8);
  EXPECT_NEAR(std::abs(q.w()), c, 1e-12);
  EXPECT_NEAR(std::abs(q.z()), sn, 1e-12);
  // Body x axis points half way between world x and y.
  const Eigen::Vector3d bx = q * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(bx.x(), h, 1e-12);
  EXPECT_NEAR(bx.y(), h, 1e-12);
  // A quarter of the way: 22.5 deg (slerp is uniform in angle, unlike a normalised lerp).
  const Eigen::Vector3d bq = s.at(0.25).attitude * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(bq.y(), bq.x()), M_PI / 8, 1e-12);
}

TEST(TrajectorySampler, SignFlippedQuaternionTakesTheShortWay) {
  // -q is the same attitude as q; a naive slerp would swing through 270 deg the other way.
  const double h = std::sqrt(0.5);
  const TrajectorySampler s(quaternion_table({{0, 0, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, -h, 0, 0, -h}}), "mem");
  const Eigen::Vector3d bx = s.at(0.5).attitude * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(bx.y(), bx.x()), M_PI / 4, 1e-12);
}

TEST(TrajectorySampler, NonUnitQuaternionsAreNormalised) {
  const TrajectorySampler s(quaternion_table({{0, 0, 0, 0, 2, 0, 0, 0}, {1, 0, 0, 0, 0, 0, 0, 3}}), "mem");
  EXPECT_NEAR(s.at(0).attitude.norm(), 1.0, 1e-12);
  // 2 -> identity, 3k -> 180 deg about z; midpoint 90 deg about z.
  const Eigen::Vector3d bx = s.at(0.5).attitude * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(bx.y(), 1.0, 1e-12);
}

TEST(TrajectorySampler, RollPitchYawAreZyx) {
  TrajectoryTable table({"t", "x", "y", "z", "roll", "pitch", "yaw"});
  const double roll = 0.3, pitch = 0.2, yaw = 0.1;
  table.append({0, 0, 0, 0, roll, pitch, yaw});
  const Eigen::Matrix3d r = TrajectorySampler(table, "mem").at(0).attitude.toRotationMatrix();
  // R = Rz(yaw) Ry(pitch) Rx(roll): textbook entries.
  EXPECT_NEAR(r(2, 0), -std::sin(pitch), 1e-12);
  EXPECT_NEAR(r(2, 1), std::cos(pitch) * std::sin(roll), 1e-12);
  EXPECT_NEAR(r(2, 2), std::cos(pitch) * std::cos(roll), 1e-12);
  EXPECT_NEAR(r(1, 0), std::cos(pitch) * std::sin(yaw), 1e-12);
  EXPECT_NEAR(r(0, 0), std::cos(pitch) * std::cos(yaw), 1e-12);
}

TEST(TrajectorySampler, CsvWithRollPitchYawRotorsReferencesAndJoint) {
  const TrajectorySampler s(TrajectoryTable::read_csv(kData + "rpy_short.csv"), "rpy_short.csv");
  const PoseSample p = s.at(0.25);
  // Yaw 0 -> 0.5 rad over 0.5 s: 0.25 rad at t = 0.25.
  const Eigen::Vector3d bx = p.attitude * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(bx.y(), bx.x()), 0.25, 1e-12);
  ASSERT_EQ(p.rotor_speeds_rad_s.size(), 4u);
  EXPECT_NEAR(p.rotor_speeds_rad_s[2], 105.0, 1e-12);
  // No vx..vz columns: velocity is the slope of the segment, (0.5, 0, 0.5) m / 0.5 s.
  EXPECT_NEAR(p.velocity_m_s.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.velocity_m_s.z(), 1.0, 1e-12);
  EXPECT_NEAR(s.at(1.5).velocity_m_s.norm(), 0.0, 1e-12);
  ASSERT_TRUE(p.reference_m.has_value());
  EXPECT_NEAR(p.reference_m->x(), 0.0, 1e-12);
  EXPECT_NEAR(s.at(0.75).reference_m->x(), 0.5, 1e-12);
  EXPECT_NEAR(s.value("arm_joint", 0.75), 0.375, 1e-12);
  EXPECT_EQ(s.path_m().size(), 4u);
  EXPECT_EQ(s.reference_path_m().size(), 4u);
}

TEST(TrajectorySampler, VelocityColumnsWinOverDifferentiation) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz"});
  table.append({0, 0, 0, 0, 1, 0, 0, 0, 3, 0, 0});
  table.append({1, 1, 0, 0, 1, 0, 0, 0, 5, 0, 0});
  EXPECT_NEAR(TrajectorySampler(table, "mem").at(0.5).velocity_m_s.x(), 4.0, 1e-12);
}

TEST(TrajectorySampler, RotorColumnsStopAtTheFirstGap) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "w1", "w2", "w4"});
  table.append({0, 0, 0, 0, 1, 0, 0, 0, 1, 2, 4});
  EXPECT_EQ(TrajectorySampler(table, "mem").at(0).rotor_speeds_rad_s.size(), 2u);
}

TEST(TrajectorySampler, StepReferenceGivesItsWaypoints) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "x_ref", "y_ref", "z_ref"});
  const double refs[][3] = {{0, 0, 1}, {0, 0, 1}, {2, 0, 1}, {2, 0, 1}, {2, 3, 1}, {2, 3, 1}};
  for (int i = 0; i < 6; ++i) table.append({0.1 * i, 0, 0, 0, 1, 0, 0, 0, refs[i][0], refs[i][1], refs[i][2]});
  const auto w = TrajectorySampler(table, "mem").waypoints_m();
  ASSERT_EQ(w.size(), 3u);
  EXPECT_TRUE(w[0].isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(w[1].isApprox(Eigen::Vector3d(2, 0, 1)));
  EXPECT_TRUE(w[2].isApprox(Eigen::Vector3d(2, 3, 1)));
}

TEST(TrajectorySampler, LinearReferenceCornersAreWaypoints) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "x_ref", "y_ref", "z_ref"});
  // (0,0,0) -> (1,0,0) -> (1,1,0) in steps of 0.25 m.
  for (int i = 0; i <= 8; ++i) {
    const double x = std::min(i, 4) * 0.25, y = std::max(i - 4, 0) * 0.25;
    table.append({0.1 * i, 0, 0, 0, 1, 0, 0, 0, x, y, 0});
  }
  const auto w = TrajectorySampler(table, "mem").waypoints_m();
  ASSERT_EQ(w.size(), 3u);
  EXPECT_TRUE(w[1].isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(TrajectorySampler(quaternion_table({{0, 0, 0, 0, 1, 0, 0, 0}}), "m").waypoints_m().empty());
}

TEST(TrajectorySampler, MissingColumnNamesFileColumnAndWhatIsAllowed) {
  const std::string path = kData + "missing_z.csv";
  const std::string msg = error_of([&] { TrajectorySampler(TrajectoryTable::read_csv(path), path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing column 'z'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("roll, pitch, yaw"), std::string::npos) << msg;
}

TEST(TrajectorySampler, NoAttitudeColumnsIsExplained) {
  const std::string path = kData + "no_attitude.csv";
  const std::string msg = error_of([&] { TrajectorySampler(TrajectoryTable::read_csv(path), path); });
  EXPECT_NE(msg.find("no attitude columns"), std::string::npos) << msg;
}

TEST(TrajectorySampler, PartialQuaternionNamesTheMissingPart) {
  TrajectoryTable table({"t", "x", "y", "z", "qw", "qx", "qy"});
  table.append({0, 0, 0, 0, 1, 0, 0});
  EXPECT_NE(error_of([&] { TrajectorySampler(table, "f.csv"); }).find("missing column 'qz'"), std::string::npos);
}

TEST(TrajectorySampler, EmptyAndZeroQuaternionAndTimeOrderAreRejected) {
  EXPECT_NE(error_of([] { TrajectorySampler(quaternion_table({}), "f.csv"); }).find("no rows"), std::string::npos);
  EXPECT_NE(error_of([] { TrajectorySampler(quaternion_table({{0, 0, 0, 0, 0, 0, 0, 0}}), "f.csv"); }).find("zero"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              TrajectorySampler(quaternion_table({{1, 0, 0, 0, 1, 0, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0}}), "f.csv");
            }).find("row 2"),
            std::string::npos);
}

TEST(TrajectorySampler, UnknownValueColumnIsInputError) {
  const TrajectorySampler s(quaternion_table({{0, 0, 0, 0, 1, 0, 0, 0}}), "f.csv");
  EXPECT_NE(error_of([&] { s.value("elbow", 0); }).find("'elbow'"), std::string::npos);
}

TEST(TrajectoryCsv, BadCellNamesLineAndColumn) {
  const std::string msg = error_of([] { TrajectoryTable::read_csv(kData + "bad_cell.csv"); });
  EXPECT_NE(msg.find("bad_cell.csv:4: column 'z'"), std::string::npos) << msg;
}

TEST(TrajectoryCsv, ShortRowNamesLine) {
  const std::string msg = error_of([] { TrajectoryTable::read_csv(kData + "short_row.csv"); });
  EXPECT_NE(msg.find("short_row.csv:3:"), std::string::npos) << msg;
}

}  // namespace
}  // namespace rotorlab
