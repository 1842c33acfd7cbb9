// Runs the real `rotorlab tune` (ROTORLAB_EXE) on the planar exercises and the 6-DoF presets, then checks
// each target INDEPENDENTLY: a fresh `rotorlab simulate` of the written tuned.yaml on the scene's own
// reference steps, measured by `rotorlab analyze --csv`, within 10 % of the target (the course's
// tolerance; the tuner aims within 2 %). Refusals: exit 2, the reason in numbers, no tuned.yaml.
#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/scratch_files.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rotorlab {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_rotorlab;

// Per process (other build folders run these tests at the same time).
std::string fresh_dir(const std::string& name) { return test::scratch_path("tune_cli_" + name); }

struct Step {
  std::string channel;
  double t_step = 0, tau = NAN, overshoot = NAN, settle = NAN;
};

// analyze --csv: channel,unit,t_step_s,t_end_s,from,to,rise_time_s,time_constant_s,overshoot_percent,
// settling_time_s,steady_state_error
std::vector<Step> analyze(const std::string& csv) {
  const CliRun r = run_rotorlab("analyze --csv --trajectory " + csv);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::vector<Step> steps;
  std::istringstream in(r.output);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (cells.size() < 10) continue;
    auto number = [](const std::string& c) { return c.empty() ? NAN : std::stod(c); };
    steps.push_back({cells[0], number(cells[2]), number(cells[7]), number(cells[8]), number(cells[9])});
  }
  return steps;
}

// Tunes `scene` with `targets`, simulates tuned.yaml afresh and returns analyze's steps of it.
std::vector<Step> tune_and_verify(const std::string& scene, const std::string& targets, const std::string& name) {
  const std::string dir = fresh_dir(name);
  const CliRun tune = run_rotorlab("tune " + scene + " " + targets + " -o " + dir);
  EXPECT_EQ(tune.exit_code, 0) << tune.output;
  for (const char* f : {"tuned.yaml", "tune_report.txt", "tune_report.json"}) {
    EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
  }
  const CliRun sim = run_rotorlab("simulate " + dir + "/tuned.yaml -o " + dir + "/check");
  EXPECT_EQ(sim.exit_code, 0) << sim.output;
  return analyze(dir + "/check/trajectory.csv");
}

void expect_steps(const std::vector<Step>& steps, const std::string& channel, double tau, int count) {
  int seen = 0;
  for (const Step& s : steps) {
    if (s.channel != channel) continue;
    ++seen;
    EXPECT_NEAR(s.tau, tau, 0.1 * tau) << channel << " step at " << s.t_step;
    EXPECT_LE(s.overshoot, 5.0) << channel << " step at " << s.t_step;
  }
  EXPECT_EQ(seen, count) << channel;
}

TEST(TuneCli, PlanarBPitchFromTheHandOut) {
  // Exercise B's hand-out (every gain 0): pitch 0.2 s, checked on its three steps 10, -5, 0 deg.
  const auto steps = tune_and_verify("scenes/exercises/planar_b_pitch.yaml", "--target pitch=0.2", "b");
  expect_steps(steps, "theta", 0.2, 3);
}

TEST(TuneCli, PlanarCPositionFromTheHandOut) {
  const std::string dir = fresh_dir("c");
  const auto steps = tune_and_verify("scenes/exercises/planar_c_position.yaml", "--target pitch=0.2 --target x=1.5", "c");
  expect_steps(steps, "x", 1.5, 2);
}

TEST(TuneCli, PlanarDHeightAndTheWholeSystem) {
  // Exercise D in mode full: height (tau 1 s) and x (1.5 s) together; the course asks the height to settle
  // within 2 cm in under 5 s (a 1 m step: the 2 % band) and the x step not to disturb it by 2 cm.
  const auto steps = tune_and_verify("scenes/exercises/planar_d_height.yaml",
                                     "--target pitch=0.2 --target x=1.5 --target height=1.0", "d");
  expect_steps(steps, "z", 1.0, 2);
  expect_steps(steps, "x", 1.5, 2);
  for (const Step& s : steps) {
    if (s.channel == "z") {
      EXPECT_LT(s.settle, 5.0);
    }
  }
}

// A 6-DoF preset with the default cascade and one x step of 1 m (the position target's own step).
std::string preset_scene(const std::string& preset) {
  const std::string path = fresh_dir("scene_" + preset) + ".yaml";
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << "airframe: {preset: " << preset << "}\n"
                      << "controller:\n  type: cascade_pid\n  rate: {kp: [35, 35, 12]}   # rad/s -> rad/s^2\n"
                      << "reference:\n  interpolation: step\n  waypoints:\n"
                      << "    - {t: 0, position: [0, 0, 1]}\n    - {t: 1, position: [1, 0, 1]}\n"
                      << "initial: {position: [0, 0, 1]}\nsimulation: {duration_s: 12, log_rate_hz: 200}\n";
  return path;
}

class TunePreset : public ::testing::TestWithParam<const char*> {};

TEST_P(TunePreset, AttitudeAndPosition) {
  const std::string preset = GetParam();
  const std::string dir = fresh_dir(preset);
  const auto steps = tune_and_verify(preset_scene(preset), "--target attitude=0.2 --target position=1.5", preset);
  expect_steps(steps, "x", 1.5, 1);
  // The attitude loop: the written file's own step experiment, re-measured by analyze.
  const auto attitude = analyze(dir + "/after/attitude.csv");
  expect_steps(attitude, "pitch", 0.2, 1);
  const std::string tuned = test::read_scratch_file(dir + "/tuned.yaml");
  EXPECT_NE(tuned.find("# tuned (rate, inner loop of attitude): attitude tau 0."), std::string::npos) << tuned;
  EXPECT_NE(tuned.find("s (target 0.2 s), overshoot 0.00 %"), std::string::npos) << tuned;
  EXPECT_NE(tuned.find("; rad/s -> rad/s^2"), std::string::npos) << tuned;  // the old comment kept
}

INSTANTIATE_TEST_SUITE_P(Presets, TunePreset, ::testing::Values("quad_x", "hexa_x"));

struct Refusal {
  const char* name;
  std::string args;
  std::vector<std::string> message;
};

class TuneRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(TuneRefusal, ExitsTwoWithTheNumbersAndWritesNothing) {
  const Refusal& c = GetParam();
  const std::string dir = fresh_dir(c.name);
  const CliRun r = run_rotorlab("tune " + c.args + " -o " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const std::string& m : c.message) EXPECT_NE(r.output.find(m), std::string::npos) << "want: " << m << "\n" << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "a refusal leaves not even an empty -o folder";
  // The ratio's bound is worked from the measured inner loop: 3 x its tau.
  const size_t inner = r.output.find("measures tau "), bound = r.output.find("needs tau >= ");
  if (inner != std::string::npos && bound != std::string::npos) {
    EXPECT_NEAR(std::stod(r.output.substr(bound + 13)), 3.0 * std::stod(r.output.substr(inner + 13)), 0.002) << r.output;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TuneRefusal,
    ::testing::Values(
        // position 0.4 s around an attitude loop of 0.2 s: 3 x (the ratio) 0.2 = 0.6 s at least.
        Refusal{"position_too_fast", "scenes/quad_x.yaml --target attitude=0.2 --target position=0.4",
                {"position tau 0.4 s is faster than the attitude loop inside it allows", "at least 3 x faster",
                 "position needs tau >= 0.5"}},
        // 5 ms motors + 0.5 ms hold: the rate loop needs 3 x 5.5 ms = 16.5 ms.
        Refusal{"rate_faster_than_motors", "scenes/quad_x.yaml --target rate=0.01",
                {"motor time constant 5 ms + half the controller period 0.5 ms = 5.5 ms", "rate needs tau >= 0.0165 s"}},
        // 63 % of 1 m in 0.05 s needs >= 2 x 0.632 / 0.05^2 = 506 m/s^2; 4 rotors x 5.57e-6 x 1500^2 = 50.1 N.
        Refusal{"z_needs_more_thrust", "scenes/quad_x.yaml --target z=0.05",
                {"needs more thrust than the rotors have", "506 m/s^2", "at most 50.1 N"}},
        Refusal{"z_speed_limited", "scenes/quad_x.yaml --target z=0.3",
                {"could not reach z tau 0.3 s", "max_speed_z_m_s 2 m/s"}},
        Refusal{"unknown_loop", "scenes/quad_x.yaml --target pich=0.2",
                {"unknown loop 'pich'", "rate, attitude, velocity, position, yaw_rate, yaw, vz, z"}},
        Refusal{"tau_not_positive", "scenes/quad_x.yaml --target attitude=0", {"attitude=0", "> 0"}},
        Refusal{"tau_not_a_number", "scenes/quad_x.yaml --target attitude=fast", {"TAU 'fast'"}},
        Refusal{"planar_inner_loop", "scenes/planar_b_pitch.yaml --target pitch_rate=0.05", {"allowed: pitch, x, height"}},
        Refusal{"not_tunable", "scenes/compare_controllers/geometric.yaml --target z=1",
                {"geometric.yaml:", "field 'controller.type'", "cascade_pid"}},
        Refusal{"exercise_a", "scenes/planar_a_open_loop.yaml --target pitch=0.2", {"field 'planar.mode'", "exercise A"}},
        Refusal{"inner_loop_open", "scenes/exercises/planar_c_position.yaml --target x=1.5",
                {"the pitch loop inside x does not reach 63 %", "--target pitch="}},
        Refusal{"no_target", "scenes/quad_x.yaml", {"--target LOOP=TAU is required"}}),
    [](const ::testing::TestParamInfo<Refusal>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace rotorlab
