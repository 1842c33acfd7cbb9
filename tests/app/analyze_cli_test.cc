// Runs the real `rotorlab analyze` (ROTORLAB_EXE) on a first-order step response built here
// (tau = 0.25 s, step of z from 1 to 2 m at t = 0.5 s): the 63 % time is tau, the 2 % settling time is
// tau ln 50, in text, CSV and JSON; exit 2 on bad input.
#include <gtest/gtest.h>

#include "rotorlab_test_build.h"  // ROTORLAB_WITH_RENDER, ROTORLAB_WITH_PLOT
#include "tests/support/cli_run.h"
#include "tests/support/scratch_files.h"

#include <cmath>
#include <filesystem>
#include <string>

#include "trajectory/trajectory_table.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_rotorlab;

CliRun run_cli(const std::string& arguments) { return run_rotorlab(arguments); }

std::string current_test() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

std::string step_csv() {
  const fs::path dir = test::make_scratch_dir("analyze_cli_" + current_test());
  TrajectoryTable table({"t", "z", "z_ref"});
  for (int i = 0; i <= 3000; ++i) {
    const double t = 0.001 * i;
    table.append({t, t < 0.5 ? 1.0 : 2.0 - std::exp(-(t - 0.5) / 0.25), t < 0.5 ? 1.0 : 2.0});
  }
  const std::string path = (dir / (current_test() + ".csv")).string();
  table.write_csv(path);
  return path;
}

// The number after `key` in `text`.
double number_after(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  if (at == std::string::npos) return NAN;
  return std::stod(text.substr(at + key.size()));
}

TEST(AnalyzeCli, TextTableHasOneRowPerStep) {
  const CliRun r = run_cli("analyze --trajectory " + step_csv());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tau63_s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nz "), std::string::npos) << r.output;
}

TEST(AnalyzeCli, AngleStepsAreAlsoPrintedInDegrees) {
  // yaw 0 -> 0.7 rad at t = 0.5 s, first order with tau = 0.25 s: 0.7 rad is 40.107 deg.
  const fs::path dir = test::make_scratch_dir("analyze_cli_" + current_test());
  TrajectoryTable table({"t", "yaw", "yaw_ref"});
  for (int i = 0; i <= 3000; ++i) {
    const double t = 0.001 * i;
    table.append({t, t < 0.5 ? 0.0 : 0.7 * (1.0 - std::exp(-(t - 0.5) / 0.25)), t < 0.5 ? 0.0 : 0.7});
  }
  const std::string csv = (dir / "yaw_step.csv").string();
  table.write_csv(csv);
  const CliRun r = run_cli("analyze --trajectory " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0.7000 (40.11 deg)"), std::string::npos) << r.output;
}

TEST(AnalyzeCli, JsonGivesTheTimeConstantAndSettlingTime) {
  const CliRun r = run_cli("analyze --trajectory " + step_csv() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(number_after(r.output, "\"time_constant_s\": "), 0.25, 0.0025);
  EXPECT_NEAR(number_after(r.output, "\"settling_time_s\": "), 0.25 * std::log(50.0), 2e-3);
  EXPECT_NEAR(number_after(r.output, "\"overshoot_percent\": "), 0.0, 1e-12);
  EXPECT_NEAR(number_after(r.output, "\"t_step_s\": "), 0.5, 1e-9);
}

TEST(AnalyzeCli, CsvHasHeaderAndRow) {
  const CliRun r = run_cli("analyze --trajectory " + step_csv() + " --csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("channel,unit,t_step_s", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("\nz,m,0.5,"), std::string::npos) << r.output;
}

// The figure comes from plot/: a build without it writes the same tables and no figure.
TEST(AnalyzeCli, OutputFolderGetsReportFilesAndFigure) {
  const fs::path dir = test::scratch_path("analyze_cli_report");
  const CliRun r = run_cli("analyze --trajectory " + step_csv() + " -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"step_response.txt", "step_response.csv", "step_response.json"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  EXPECT_EQ(fs::exists(dir / "step_z.png"), ROTORLAB_WITH_PLOT == 1);
}

TEST(AnalyzeCli, BadInputExitsTwo) {
  EXPECT_EQ(run_cli("analyze").exit_code, 2);
  EXPECT_EQ(run_cli("analyze --trajectory /nonexistent/t.csv").exit_code, 2);
  EXPECT_EQ(run_cli("analyze --trajectory " + step_csv() + " --json --csv").exit_code, 2);
  EXPECT_EQ(run_cli("analyze --trajectory " + step_csv() + " --xml").exit_code, 2);
}

}  // namespace
}  // namespace rotorlab
