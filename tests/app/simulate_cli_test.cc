// Runs the real `rotorlab simulate` program (ROTORLAB_EXE) on scene files and checks exit codes, the
// trajectory CSV schema, hover physics worked out by hand, divergence, and that the shipped preset
// scenes reach every waypoint. Runs with the source directory as cwd (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/output_state.h"
#include "tests/support/scratch_files.h"
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/loader/load_scene.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

// Per-process names: ctest -j runs these tests in parallel, and other build folders may run them too.
std::string temp_path(const std::string& name) {
  return test::scratch_path("simulate_cli_" + name);
}

testing::CliRun run_simulate(const std::string& arguments) { return testing::run_rotorlab("simulate " + arguments); }

// A fresh, empty output folder for one test, removed again when the test ends.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) : path_(temp_path(name)) { fs::remove_all(path_); }
  ~ScratchDir() { fs::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The documented schema (docs/reference/trajectory-csv.md), written out by hand.
std::vector<std::string> documented_columns(int n) {
  std::vector<std::string> c = {"t", "x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz",
                                "roll", "pitch", "yaw", "p", "q", "r"};
  for (int i = 1; i <= n; ++i) c.push_back("w" + std::to_string(i));
  for (int i = 1; i <= n; ++i) c.push_back("w" + std::to_string(i) + "_cmd");
  for (const char* s : {"x_ref", "y_ref", "z_ref", "yaw_ref", "thrust", "tau_x", "tau_y", "tau_z"}) c.push_back(s);
  return c;
}

std::vector<std::string> yaml_files_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// "# expect: TEXT" lines of a bad scene: what its error message must contain.
std::vector<std::string> expectations(const std::string& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  const std::string tag = "# expect: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(tag, 0) == 0) out.push_back(line.substr(tag.size()));
  }
  return out;
}

TEST(SimulateCli, EveryBadSceneExits2WithItsMessageAndWritesNothing) {
  const std::vector<std::string> scenes = yaml_files_in("tests/data/bad_scenes");
  ASSERT_GE(scenes.size(), 10u);
  for (const std::string& scene : scenes) {
    const ScratchDir scratch("bad");
    const std::string& dir = scratch.path();
    const testing::CliRun run = run_simulate(scene + " -o " + dir);
    EXPECT_EQ(run.exit_code, 2) << scene << "\n" << run.output;
    const std::vector<std::string> expected = expectations(scene);
    EXPECT_FALSE(expected.empty()) << scene << " has no '# expect:' line";
    for (const std::string& text : expected) {
      EXPECT_NE(run.output.find(text), std::string::npos) << scene << "\nexpected: " << text << "\ngot: " << run.output;
    }
    EXPECT_FALSE(fs::exists(fs::path(dir) / "trajectory.csv")) << scene;
  }
}

TEST(SimulateCli, BadCommandLinesExit2) {
  const std::string scene = "tests/data/scenes/hover_quad_x.yaml";
  const ScratchDir scratch("bad_args");
  const std::string& dir = scratch.path();
  const std::pair<std::string, std::string> cases[] = {
      {scene, "option -o DIR is required"},
      {"-o " + dir, "expected one scene file, got 0"},
      {scene + " " + scene + " -o " + dir, "expected one scene file, got 2"},
      {scene + " -o " + dir + " --frobnicate", "unknown option '--frobnicate'"},
      {scene + " -o " + dir + " --duration abc", "option --duration 'abc': allowed: a number > 0"},
      {scene + " -o " + dir + " --duration 0", "option --duration '0': allowed: a number > 0"},
      {scene + " -o " + dir + " --log-rate 5hz", "option --log-rate '5hz': allowed: a number > 0"},
      {scene + " -o " + dir + " --log-rate", "option --log-rate needs a value"},
      {"tests/data/scenes/no_such_scene.yaml -o " + dir, "no_such_scene.yaml: cannot open scene file"},
  };
  for (const auto& [arguments, message] : cases) {
    const testing::CliRun run = run_simulate(arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(message), std::string::npos) << arguments << "\n" << run.output;
  }
  EXPECT_FALSE(fs::exists(fs::path(dir) / "trajectory.csv"));
}

// Hover at a waypoint, checked against numbers worked out from the scene's values by hand:
// m = 1.2 kg, g = 9.81, C_T = 8e-6, position (0.5, -0.5, 2) m, yaw 30 deg.
void check_hover(const std::string& scene, int n) {
  const ScratchDir scratch("hover_" + std::to_string(n));
  const std::string& dir = scratch.path();
  const testing::CliRun run = run_simulate(scene + " -o " + dir + "/nested");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string csv = dir + "/nested/trajectory.csv";
  EXPECT_TRUE(testing::temporaries_in(fs::path(csv).parent_path().string()).empty());
  const TrajectoryTable t = TrajectoryTable::read_csv(csv);
  EXPECT_EQ(t.columns(), documented_columns(n));
  ASSERT_GE(t.rows(), 100u);  // 3 s at 50 Hz

  const double weight_N = 1.2 * 9.81;
  const double hover_rad_s = std::sqrt(weight_N / (n * 8.0e-6));  // 606.5 (quad), 495.2 (hexa)
  const double yaw_rad = 30.0 * M_PI / 180.0;
  const std::vector<double>& time = t.column("t");
  EXPECT_NEAR(time[1] - time[0], 1.0 / 50.0, 1e-9);  // log_rate_hz: 50
  EXPECT_NEAR(time.back(), 3.0, 0.021);
  for (size_t k = 0; k < t.rows(); ++k) {
    EXPECT_NEAR(t.column("x")[k], 0.5, 1e-3);
    EXPECT_NEAR(t.column("y")[k], -0.5, 1e-3);
    EXPECT_NEAR(t.column("z")[k], 2.0, 1e-3);
    EXPECT_NEAR(t.column("z_ref")[k], 2.0, 1e-12);
    EXPECT_NEAR(t.column("vz")[k], 0.0, 1e-3);
    EXPECT_NEAR(t.column("yaw")[k], yaw_rad, 1e-3);
    EXPECT_NEAR(t.column("yaw_ref")[k], yaw_rad, 1e-9);
    // A yaw of 30 deg about z: q = (cos 15 deg, 0, 0, sin 15 deg).
    EXPECT_NEAR(t.column("qw")[k], std::cos(yaw_rad / 2), 1e-3);
    EXPECT_NEAR(t.column("qz")[k], std::sin(yaw_rad / 2), 1e-3);
    EXPECT_NEAR(t.column("thrust")[k], weight_N, 0.01 * weight_N);
    for (int i = 1; i <= n; ++i) {
      EXPECT_NEAR(t.column("w" + std::to_string(i))[k], hover_rad_s, 0.005 * hover_rad_s) << "row " << k;
      EXPECT_NEAR(t.column("w" + std::to_string(i) + "_cmd")[k], hover_rad_s, 0.005 * hover_rad_s);
    }
  }
}

TEST(SimulateCli, QuadHoversAtTheReferenceWithHandWorkedRotorSpeeds) {
  check_hover("tests/data/scenes/hover_quad_x.yaml", 4);
}

TEST(SimulateCli, HexaHoversAtTheReferenceWithHandWorkedRotorSpeeds) {
  check_hover("tests/data/scenes/hover_hexa_x.yaml", 6);
}

TEST(SimulateCli, LogRateAndDurationOverrideTheScene) {
  const ScratchDir scratch("overrides");
  const std::string& dir = scratch.path();
  const testing::CliRun run = run_simulate("tests/data/scenes/hover_quad_x.yaml -o " + dir + " --log-rate 10 --duration 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const TrajectoryTable t = TrajectoryTable::read_csv(dir + "/trajectory.csv");
  const std::vector<double>& time = t.column("t");
  ASSERT_GE(t.rows(), 10u);
  EXPECT_NEAR(time[0], 0.0, 1e-12);
  for (size_t k = 1; k < t.rows(); ++k) EXPECT_NEAR(time[k] - time[k - 1], 0.1, 1e-9);
  EXPECT_LE(time.back(), 1.0 + 1e-9);
  EXPECT_GE(time.back(), 0.9 - 1e-9);
}

TEST(SimulateCli, FreeFallDivergesAtTheRunawayLimitAndKeepsTheRows) {
  // Rotors stopped from the origin: |z| = g t^2 / 2 reaches the 1e4 m runaway limit at t = sqrt(2e4 / g).
  const double t_limit_s = std::sqrt(2.0e4 / 9.81);  // 45.15 s
  const ScratchDir scratch("diverge");
  const std::string& dir = scratch.path();
  const testing::CliRun run = run_simulate("tests/data/scenes/free_fall_diverges.yaml -o " + dir);
  EXPECT_EQ(run.exit_code, 3) << run.output;
  const std::string tag = "diverged at t = ";
  const size_t at = run.output.find(tag);
  ASSERT_NE(at, std::string::npos) << run.output;
  EXPECT_NEAR(std::stod(run.output.substr(at + tag.size())), t_limit_s, 0.01) << run.output;

  const TrajectoryTable t = TrajectoryTable::read_csv(dir + "/trajectory.csv");
  const double last_s = t.column("t").back();
  EXPECT_LE(last_s, t_limit_s);
  EXPECT_GE(last_s, t_limit_s - 0.1 - 1e-9);  // logged at 10 Hz up to the stop
  EXPECT_NEAR(t.column("vz").back(), -9.81 * last_s, 1e-6 * 9.81 * last_s);
  EXPECT_NEAR(t.column("z").back(), -0.5 * 9.81 * last_s * last_s, 1e-3);
  EXPECT_NEAR(t.column("x").back(), 0.0, 1e-9);
}

// Saturation is a flight check: rotors that top out 7 % above hover speed, told to climb 5 m at t = 1 s, sit
// at their limit from the step on (a warning, exit 0; --strict exit 3); quad_x's shipped steps (the preset's
// headroom) and a hover do not warn.
TEST(SimulateCli, RotorsPinnedAtTheirLimitWarnAsSaturation) {
  const ScratchDir scratch("saturation");
  const testing::CliRun pinned = run_simulate("tests/data/scenes/saturating_climb.yaml -o " + scratch.path());
  EXPECT_EQ(pinned.exit_code, 0) << pinned.output;
  EXPECT_NE(pinned.output.find("warning: rotors saturated from t = 1 s for "), std::string::npos) << pinned.output;
  const testing::CliRun strict = run_simulate("tests/data/scenes/saturating_climb.yaml --strict -o " + scratch.path());
  EXPECT_EQ(strict.exit_code, 3) << strict.output;
  for (const char* calm : {"tests/data/scenes/hover_quad_x.yaml", "scenes/quad_x.yaml"}) {
    const testing::CliRun run = run_simulate(std::string(calm) + " -o " + scratch.path());
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(run.output.find("saturated"), std::string::npos) << calm << "\n" << run.output;
  }
}

TEST(SimulateCli, EveryShippedSceneLoadsAndRuns) {
  const std::vector<std::string> scenes = yaml_files_in("scenes");
  ASSERT_GE(scenes.size(), 7u);
  for (const std::string& scene : scenes) {
    EXPECT_NO_THROW(load_scene(scene)) << scene;
    const ScratchDir scratch("shipped");
    const std::string& dir = scratch.path();
    const testing::CliRun run = run_simulate(scene + " -o " + dir + " --duration 0.2");
    EXPECT_EQ(run.exit_code, 0) << scene << "\n" << run.output;
    EXPECT_TRUE(fs::exists(fs::path(dir) / "trajectory.csv")) << scene;
  }
}

// Closest approach to waypoint i while it is the target: from its time to the next waypoint's (step
// references); smooth references pass through it at t_i, so the window opens at the previous waypoint.
double closest_approach_m(const TrajectoryTable& t, const Scene& scene, size_t i) {
  const auto& w = scene.reference.waypoints;
  const bool step = scene.reference.interpolation == Interpolation::kStep;
  const double from_s = step || i == 0 ? w[i].t_s : w[i - 1].t_s;
  const double to_s = i + 1 < w.size() ? w[i + 1].t_s : scene.simulation.duration_s;
  double best = INFINITY;
  for (size_t k = 0; k < t.rows(); ++k) {
    const double time = t.column("t")[k];
    if (time < from_s - 1e-9 || time > to_s + 1e-9) continue;
    const Eigen::Vector3d p(t.column("x")[k], t.column("y")[k], t.column("z")[k]);
    best = std::min(best, (p - w[i].position_m).norm());
  }
  return best;
}

TEST(SimulateCli, PresetScenesReachEveryWaypointWithinTenCentimetres) {
  for (const char* name : {"default", "quad_plus", "quad_x", "hexa_plus", "hexa_x", "octo_x", "tilted_hexa"}) {
    const std::string scene_file = std::string("scenes/") + name + ".yaml";
    const Scene scene = load_scene(scene_file);
    const ScratchDir scratch(name);
    const std::string& dir = scratch.path();
    const testing::CliRun run = run_simulate(scene_file + " -o " + dir);
    ASSERT_EQ(run.exit_code, 0) << scene_file << "\n" << run.output;
    const TrajectoryTable t = TrajectoryTable::read_csv(dir + "/trajectory.csv");
    ASSERT_GE(scene.reference.waypoints.size(), 4u) << scene_file;
    for (size_t i = 0; i < scene.reference.waypoints.size(); ++i) {
      EXPECT_LT(closest_approach_m(t, scene, i), 0.1) << scene_file << " waypoint " << i + 1;
    }
  }
}

}  // namespace
}  // namespace rotorlab
