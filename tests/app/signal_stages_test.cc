// Every stop signal at a stage reached by the program's own hook (core/stage_hook.h), never after a delay:
// the command stops, removes its temporaries and its lock, and exits 128 + the signal; a stage that does
// not poll (a hang inside a library call, made by the hook) is ended by the watchdog all the same, and the
// folders the command made go too if it left them empty; the
// next run into a folder a killed run left removes what it left, with a note.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/support/output_state.h"
#include "tests/support/scratch_files.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;

std::string scratch() {
  static const std::string dir = test::make_scratch_dir("signal_stages");
  return dir;
}

const std::string kHover = "tests/data/scenes/hover_quad_x.yaml";

// The hover scene made long (2000 s at 0.1 ms: minutes of work), so only a stop ends it early.
const std::string& long_scene() {
  static const std::string path = [] {
    std::string text = test::read_scratch_file(kHover);
    text.replace(text.find("duration_s: 3"), 13, "duration_s: 2000");
    text.replace(text.find("dynamics_step_s: 0.001"), 22, "dynamics_step_s: 0.0001");
    text.replace(text.find("controller_period_s: 0.002"), 26, "controller_period_s: 0.001");
    return test::write_scratch_file(scratch(), "long.yaml", text);
  }();
  return path;
}

// Exit 128 + N, the interruption said, and nothing left: no final file, no temporary, no lock.
void expect_stopped(const CliRun& r, int code, const std::string& dir) {
  EXPECT_EQ(r.exit_code, code) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  EXPECT_TRUE(testing::final_files_in(dir).empty()) << testing::final_files_in(dir).front();
  EXPECT_TRUE(testing::temporaries_in(dir).empty()) << testing::temporaries_in(dir).front();
  EXPECT_FALSE(fs::exists(fs::path(dir) / ".rotorlab.lock"));
  EXPECT_EQ(r.output.find("hang ended"), std::string::npos) << r.output;
}

TEST(SignalStages, EveryStopSignalDuringASimulationExitsWithItsCode) {
  const std::pair<const char*, int> signals[] = {{"TERM", 143}, {"HUP", 129}, {"QUIT", 131}, {"PIPE", 141}};
  for (const auto& [name, code] : signals) {
    const std::string dir = scratch() + "/simulate_" + name;
    expect_stopped(testing::run_rotorlab_signalled("simulate " + long_scene() + " -o " + dir,
                                                   std::string("simulate/steps:") + name),
                   code, dir);
  }
}

TEST(SignalStages, TuneStopsBetweenExperiments) {
  const std::string dir = scratch() + "/tune";
  expect_stopped(testing::run_rotorlab_signalled("tune " + kHover + " -o " + dir + " --target attitude=0.2",
                                                 "tune/experiments:TERM"),
                 143, dir);
}

TEST(SignalStages, AnalyzeStopsBetweenChannels) {
  const std::string input = scratch() + "/analyze_input";
  ASSERT_EQ(testing::run_rotorlab("simulate " + kHover + " -o " + input).exit_code, 0);
  const std::string dir = scratch() + "/analyze";
  expect_stopped(testing::run_rotorlab_signalled("analyze --trajectory " + input + "/trajectory.csv -o " + dir,
                                                 "analyze/channels:INT"),
                 130, dir);
}

// The hook raises the signal and then blocks as a library call that never polls would: the watchdog still
// ends the command, with the lock and the temporaries removed.
TEST(SignalStages, AStageThatDoesNotPollIsEndedByTheWatchdog) {
  const std::string dir = scratch() + "/hang_simulate";
  const CliRun r = testing::run_rotorlab_signalled("simulate " + long_scene() + " -o " + dir, "simulate/locked:TERM:hang");
  expect_stopped(r, 143, dir);
  EXPECT_NE(r.output.find("stopping now"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));  // made by the command and left empty
  const std::string video = scratch() + "/hang_render";
  const CliRun v = testing::run_rotorlab_signalled(
      "render --trajectory tests/render/data/rpy_short.csv -o " + video + " --width 160 --height 96 --fps 30 --msaa 0 --quiet",
      "render/frames:INT:hang");
  expect_stopped(v, 130, video);
}

// plot polls before each figure (one run) and each sheet (several runs on the same axes); a figure call that
// does not poll is ended by the watchdog. Either way nothing is left, not even the folders it made.
TEST(SignalStages, PlotStopsBeforeItsFigures) {
  const std::string csv = "tests/render/data/rpy_short.csv";
  const std::string one = scratch() + "/plot_one";
  expect_stopped(testing::run_rotorlab_signalled("plot --trajectory " + csv + " -o " + one, "plot/figures:INT"), 130, one);
  EXPECT_FALSE(fs::exists(one));
  const std::string two = scratch() + "/plot_two";
  expect_stopped(testing::run_rotorlab_signalled("plot --trajectory " + csv + " --trajectory " + csv + " -o " + two,
                                                 "plot/figures:TERM"),
                 143, two);
  EXPECT_FALSE(fs::exists(two));
  const std::string hang = scratch() + "/plot_hang";
  const CliRun r = testing::run_rotorlab_signalled("plot --trajectory " + csv + " -o " + hang, "plot/figures:TERM:hang");
  expect_stopped(r, 143, hang);
  EXPECT_NE(r.output.find("stopping now"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(hang));
}

// The watchdog removes an output folder the command made and left empty, with the parents it made; a
// folder the user had stays, empty or not.
TEST(SignalStages, TheWatchdogRemovesOnlyTheFoldersTheCommandMade) {
  const std::string made = scratch() + "/made_parent/made";
  expect_stopped(testing::run_rotorlab_signalled("simulate " + long_scene() + " -o " + made, "simulate/locked:TERM:hang"),
                 143, made);
  EXPECT_FALSE(fs::exists(scratch() + "/made_parent"));
  const std::string had = scratch() + "/had";
  fs::create_directories(had);
  expect_stopped(testing::run_rotorlab_signalled("simulate " + long_scene() + " -o " + had, "simulate/locked:INT:hang"),
                 130, had);
  EXPECT_TRUE(fs::is_directory(had));
  const std::string kept = scratch() + "/had_parent";
  fs::create_directories(kept);
  std::ofstream(kept + "/notes.txt") << "the user's";
  expect_stopped(testing::run_rotorlab_signalled("simulate " + long_scene() + " -o " + kept + "/new", "simulate/locked:TERM:hang"),
                 143, kept + "/new");
  EXPECT_FALSE(fs::exists(kept + "/new"));
  EXPECT_TRUE(fs::is_regular_file(kept + "/notes.txt"));
}

pid_t ended_process() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

TEST(SignalStages, TheNextRunRemovesWhatAKilledRunLeft) {
  const std::string dir = scratch() + "/stale";
  fs::create_directories(dir + "/plots");
  const std::string pid = std::to_string(ended_process());
  std::ofstream(dir + "/.rotorlab.lock") << pid << "\n";
  std::ofstream(dir + "/video.tmp." + pid + ".a1B2c3.mp4") << "half a video";
  fs::create_directories(dir + "/frames.tmp." + pid + ".Zz9Yy8");
  std::ofstream(dir + "/plots/position.tmp." + pid + ".q1w2e3.png") << "half a figure";
  std::ofstream(dir + "/notes.tmp.txt") << "not ours";  // not a temporary's name: kept
  const CliRun r = testing::run_rotorlab("simulate " + kHover + " -o " + dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("took over the lock left by pid " + pid), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("removed 3 temporaries left by a run that was killed"), std::string::npos) << r.output;
  EXPECT_EQ(testing::temporaries_in(dir), std::vector<std::string>{dir + "/notes.tmp.txt"});
  EXPECT_TRUE(fs::exists(dir + "/trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir + "/.rotorlab.lock"));
}

}  // namespace
}  // namespace rotorlab
