// Runs the real `rotorlab compare` (ROTORLAB_EXE) on the PNG fixtures in tests/app/data (described in
// compare_fixtures.md) and checks its exit codes: 0 within tolerance, 1 outside, 2 bad input.
#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/scratch_files.h"

#include <filesystem>
#include <fstream>
#include <string>

namespace rotorlab {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_rotorlab;

CliRun run_compare(const std::string& arguments) { return run_rotorlab("compare " + arguments); }

class CompareCli : public ::testing::Test {
 protected:
  static std::string path(const std::string& name) {
    return std::string(ROTORLAB_SOURCE_DIR) + "/tests/app/data/compare_" + name;
  }
  static std::string scratch(const std::string& name) {
    return test::scratch_path("compare_cli_" + name);
  }
};

TEST_F(CompareCli, WithinToleranceExitsZero) {
  const CliRun r = run_compare(path("base.png") + " " + path("noisy.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("match"), std::string::npos) << r.output;
}

TEST_F(CompareCli, RealChangeExitsOneAndWritesTheDiff) {
  const std::string diff = scratch("diff.png");
  fs::remove(diff);
  const CliRun r = run_compare(path("base.png") + " " + path("changed.png") + " --diff " + diff);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  // The 10x10 block differs by 150 > 16: 100 of 1200 pixels = 8.333 %.
  EXPECT_NE(r.output.find("100 pixels (8.333 %)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("max difference 150"), std::string::npos) << r.output;
  std::ifstream png(diff, std::ios::binary);  // the diff's pixels are checked in render_image_compare_test
  char signature[4] = {};
  png.read(signature, 4);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  // The same diff image is a valid input again, and differs from the base.
  EXPECT_EQ(run_compare(diff + " " + path("base.png")).exit_code, 1);
}

TEST_F(CompareCli, LooserOptionsAcceptTheChange) {
  EXPECT_EQ(run_compare(path("base.png") + " " + path("changed.png") + " --fraction 0.1").exit_code, 0);
  EXPECT_EQ(run_compare(path("base.png") + " " + path("changed.png") + " --tolerance 160").exit_code, 0);
  EXPECT_EQ(run_compare(path("base.png") + " " + path("noisy.png") + " --tolerance 2 --fraction 0").exit_code, 1);
}

TEST_F(CompareCli, BadInputExitsTwoWithAMessage) {
  CliRun r = run_compare(path("base.png") + " " + path("missing.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("missing.png"), std::string::npos) << r.output;
  r = run_compare(path("base.png") + " " + path("small.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("size mismatch"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("40x30"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("20x30"), std::string::npos) << r.output;
  EXPECT_EQ(run_compare(path("base.png")).exit_code, 2);
  EXPECT_EQ(run_compare(path("base.png") + " " + path("noisy.png") + " --tolerance 300").exit_code, 2);
  EXPECT_EQ(run_compare(path("base.png") + " " + path("noisy.png") + " --fraction x").exit_code, 2);
  EXPECT_EQ(run_compare(path("base.png") + " " + path("noisy.png") + " --fuzz 3").exit_code, 2);
}

}  // namespace
}  // namespace rotorlab
