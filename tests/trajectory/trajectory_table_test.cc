// TrajectoryTable::read_csv as an importer of other tools' files: quoted cells, ';' separators with
// decimal commas, header aliases, and the messages for what it refuses.
#include "trajectory/trajectory_table.h"

#include <gtest/gtest.h>
#include "tests/support/scratch_files.h"
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace rotorlab {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = test::scratch_path("trajectory_table_" + name);
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    TrajectoryTable::read_csv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryTableRead, QuotedHeaderAndCells) {
  const TrajectoryTable t =
      TrajectoryTable::read_csv(write_file("quoted.csv", "\"t\", \"x\" ,\"y\",\"z\"\n0,1,\"2.5\",3\n0.1,1.5,2,\"-4\"\n"));
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t", "x", "y", "z"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("y")[0], 2.5);
  EXPECT_EQ(t.column("z")[1], -4.0);
}

TEST(TrajectoryTableRead, SemicolonsWithDecimalCommas) {
  const TrajectoryTable t = TrajectoryTable::read_csv(write_file("semicolon.csv", "t;x;y;z\n0;1,25;2;3\n0,5;1.5;2;3\n"));
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t", "x", "y", "z"}));
  EXPECT_EQ(t.column("x")[0], 1.25);
  EXPECT_EQ(t.column("t")[1], 0.5);
}

TEST(TrajectoryTableRead, AliasesBecomeRotorlabNames) {
  const TrajectoryTable t = TrajectoryTable::read_csv(
      write_file("aliases.csv", "Time,x_m,y_m,z_m,q0,q1,q2,q3,phi,theta,psi,battery_V\n0,1,2,3,1,0,0,0,0,0,0,12\n"));
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t", "x", "y", "z", "qw", "qx", "qy", "qz", "roll", "pitch", "yaw",
                                                   "battery_V"}));
}

TEST(TrajectoryTableRead, RefusesWithFileLineAndColumn) {
  std::string path = write_file("twice.csv", "Time,time_s,x\n0,0,1\n");
  EXPECT_EQ(error_of(path), path + ":1: header column 2 'time_s' repeats column 1 ('t'); each column may appear once");
  path = write_file("open_quote.csv", "t,x\n0,\"1\n");
  EXPECT_EQ(error_of(path), path + ":2: a quoted cell has no closing '\"'");
  path = write_file("comma_in_comma_file.csv", "t,x\n0,\"1,5\"\n");
  EXPECT_EQ(error_of(path), path + ":2: column 'x': '1,5' is not a finite number");
  path = write_file("short_row.csv", "t;x;y\n0;1\n");
  EXPECT_EQ(error_of(path), path + ":2: expected 3 values (one per header column), got 2");
}

TEST(TrajectoryTableRead, APlanarRunsOwnColumnsAreNotTakenForAliases) {
  // The planar model logs `theta` beside `pitch` and its thrust `T` beside the time `t`: an alias (theta
  // for pitch, T for t by case) applies only to a column the file does not have under its own name.
  const TrajectoryTable t = TrajectoryTable::read_csv(
      write_file("planar.csv", "t,x,z,pitch,x_p,z_p,theta,theta_ref,T,tau\n0,0,1,0.1,0,-1,0.1,0,4.9,0\n"));
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t", "x", "z", "pitch", "x_p", "z_p", "theta", "theta_ref", "T", "tau"}));
  // Without pitch and t of its own, the same names are read as aliases.
  const TrajectoryTable other = TrajectoryTable::read_csv(write_file("euler.csv", "T,x,theta\n0,1,0.1\n"));
  EXPECT_EQ(other.columns(), (std::vector<std::string>{"t", "x", "pitch"}));
}

TEST(TrajectoryTableRead, WhatRotorlabWritesReadsBackUnchanged) {
  TrajectoryTable written({"t", "x", "qw", "w1_cmd", "yaw_ref"});
  written.append({0.0, 1.0, 1.0, 400.0, -0.5});
  const std::string path = write_file("roundtrip.csv", "");
  written.write_csv(path);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,qw,w1_cmd,yaw_ref");
  const TrajectoryTable read = TrajectoryTable::read_csv(path);
  EXPECT_EQ(read.columns(), written.columns());
  EXPECT_EQ(read.column("yaw_ref")[0], -0.5);
}

}  // namespace
}  // namespace rotorlab
