// rotorlab batch on this machine (app/cmd_batch.cc): every entry of a manifest run by child processes, a bad
// entry a failed row with the single command's own message, summary.csv with the step numbers `analyze`
// gives, up-to-date entries skipped, a bad manifest refused before any work, Ctrl-C leaving no half entry.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include "app/batch/csv_rows.h"
#include "render/image/png_io.h"
#include "render/video/video_probe.h"
#include "tests/support/cli_run.h"
#include "tests/support/output_state.h"
#include "tests/support/scratch_files.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_rotorlab;

std::string read_text(const fs::path& path) { return test::read_scratch_file(path); }

// The hover_quad_x test airframe with a 0.5 m climb commanded at t = 0.5 s: a z step for analyze.
std::string step_scene() {
  std::string text = read_text(ROTORLAB_SOURCE_DIR "/tests/data/scenes/hover_quad_x.yaml");
  const std::string hover = "    - {t: 0, position: [0.5, -0.5, 2.0], yaw_deg: 30}\n";
  text.replace(text.find(hover), hover.size(), hover + "    - {t: 0.5, position: [0.5, -0.5, 2.5]}\n");
  return text;
}

// The line of a command's output that names the error ("rotorlab CMD: error: ...").
std::string error_line(const std::string& output) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (line.find(": error: ") != std::string::npos) return line;
  }
  return "";
}

std::map<std::string, CsvRow> rows_by_id(const std::vector<CsvRow>& rows) {
  std::map<std::string, CsvRow> by_id;
  for (size_t i = 1; i < rows.size(); ++i) by_id[rows[i][0]] = rows[i];
  return by_id;
}

size_t column(const std::vector<CsvRow>& rows, const std::string& name) {
  for (size_t i = 0; i < rows[0].size(); ++i) {
    if (rows[0][i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

class BatchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_scratch_dir("batch_cli");
    fs::create_directories(path("subs/ann"));
    fs::create_directories(path("subs/ben"));
    fs::create_directories(path("subs/cat"));  // no scene: a failed row, not a stopped batch
    std::ofstream(path("subs/ann/scene.yaml")) << step_scene();
    fs::copy_file(ROTORLAB_SOURCE_DIR "/tests/data/scenes/hover_quad_x.yaml", path("subs/ben/scene.yaml"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& rel) const { return (fs::path(dir_) / rel).string(); }
  std::string manifest(const std::string& entries, const std::string& options = kOptions) {
    std::ofstream(path("m.yaml")) << "options: " << options << "\nentries:\n" << entries;
    return path("m.yaml");
  }
  CliRun batch(const std::string& extra = "") { return run_rotorlab("batch " + path("m.yaml") + " -o " + path("out") + extra); }

  static constexpr const char* kOptions = "{width: 96, height: 54, fps: 10, duration: 3, quality: draft}";
  std::string dir_;
};

TEST_F(BatchCli, RunsEveryEntryKeepsGoingAndSummarises) {
  ASSERT_EQ(run_rotorlab("simulate " + path("subs/ann/scene.yaml") + " -o " + path("sim") + " --duration 3").exit_code, 0);
  fs::copy_file(ROTORLAB_SOURCE_DIR "/tests/data/scenes/diverges_at_start.yaml", path("fall.yaml"));
  manifest("  - glob: subs/*/scene.yaml\n"
           "  - {id: fall, scene: fall.yaml, options: {duration: 5}}\n"
           "  - {id: csv, trajectory: sim/trajectory.csv, scene: subs/ann/scene.yaml}\n");
  const CliRun r = batch(" --jobs 3");
  ASSERT_EQ(r.exit_code, 1) << r.output;  // some entry is not ok
  const std::vector<CsvRow> rows = parse_csv(read_text(path("out/summary.csv")));
  ASSERT_EQ(rows.size(), 6u) << r.output;
  std::vector<std::string> ids, statuses, codes;
  for (size_t i = 1; i < rows.size(); ++i) {
    ids.push_back(rows[i][0]);
    statuses.push_back(rows[i][1]);
    codes.push_back(rows[i][2]);
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"ann", "ben", "cat", "fall", "csv"}));  // manifest order
  EXPECT_EQ(statuses, (std::vector<std::string>{"ok", "ok", "bad input", "diverged", "ok"}));
  EXPECT_EQ(codes, (std::vector<std::string>{"0", "0", "2", "3", "0"}));
  auto by_id = rows_by_id(rows);
  // The failed rows say what the single command says.
  const CliRun single = run_rotorlab("run " + path("subs/cat/scene.yaml") + " -o " + path("single"));
  EXPECT_EQ(by_id["cat"][3], error_line(single.output));
  EXPECT_FALSE(by_id["cat"][3].empty());
  EXPECT_NE(by_id["fall"][3].find("rotorlab run: simulation diverged at t = 0 s"), std::string::npos) << by_id["fall"][3];
  // The same simulation as `simulate`, and the same step numbers as `analyze`.
  EXPECT_EQ(read_text(path("out/ann/trajectory.csv")), read_text(path("sim/trajectory.csv")));
  EXPECT_EQ(read_text(path("out/csv/trajectory.csv")), read_text(path("sim/trajectory.csv")));
  const std::vector<CsvRow> steps =
      parse_csv(run_rotorlab("analyze --csv --trajectory " + path("sim/trajectory.csv") + " 2>/dev/null").output);
  ASSERT_GE(steps.size(), 2u);
  size_t z = 1;
  while (z < steps.size() && steps[z][0] != "z") ++z;
  ASSERT_LT(z, steps.size()) << "no z step";
  // The csv entry is analysed from the same file: the same digits. `run` analyses its table before the CSV
  // rounds it to 9 significant digits: the same numbers to that rounding.
  for (const char* m : {"rise_time_s", "overshoot_percent", "settling_time_s", "steady_state_error"}) {
    const std::string expected = steps[z][column(steps, m)];
    EXPECT_EQ(by_id["csv"][column(rows, std::string("z_") + m)], expected) << m;
    EXPECT_NEAR(std::stod(by_id["ann"][column(rows, std::string("z_") + m)]), std::stod(expected), 1e-7) << m;
  }
  // A 0.5 m climb by this controller: a rise time well inside the 2.5 s window, settled before its end.
  EXPECT_GT(std::stod(by_id["ann"][column(rows, "z_rise_time_s")]), 0.3);
  EXPECT_LT(std::stod(by_id["ann"][column(rows, "z_settling_time_s")]), 2.5);
  // Each ok entry: its video (3 s at 10 fps), a poster frame of the video's size, the overview plot.
  for (const char* id : {"ann", "ben", "csv"}) {
    const VideoInfo v = probe_video(path(std::string("out/") + id + "/video.mp4"));
    EXPECT_EQ(v.frames, 30) << id;
    const Image poster = read_png(path(std::string("out/") + id + "/poster.png"));
    EXPECT_EQ(poster.width, 96) << id;
    EXPECT_TRUE(fs::exists(path(std::string("out/") + id + "/plots/overview.png"))) << id;
  }
  EXPECT_FALSE(fs::exists(path("out/fall/video.mp4")));  // diverged before its second row: nothing to draw
  EXPECT_TRUE(testing::temporaries_in(path("out")).empty());
  EXPECT_FALSE(fs::exists(path("out/.rotorlab.lock")));
  const std::string html = read_text(path("out/index.html"));
  size_t cards = 0;
  for (size_t at = 0; (at = html.find("<div class=\"card", at)) != std::string::npos; ++at) ++cards;
  EXPECT_EQ(cards, 5u);
  EXPECT_NE(r.output.find("[5/5]"), std::string::npos) << r.output;  // progress as entries finish
}

// A run whose rotors sat at their limit (tests/data/scenes/saturating_climb.yaml) is a "warning" row whose
// message is the flight check's line (not the last command's silence), while exit codes stay 0; a calm hover
// beside it is "ok".
TEST_F(BatchCli, SaturatedRotorsMakeAWarningRowWithTheFlightChecksMessage) {
  fs::copy_file(ROTORLAB_SOURCE_DIR "/tests/data/scenes/saturating_climb.yaml", path("subs/cat/scene.yaml"));
  manifest("  - {id: pinned, scene: subs/cat/scene.yaml}\n  - {id: calm, scene: subs/ben/scene.yaml}\n");
  const CliRun run = batch();
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto rows = rows_by_id(parse_csv(read_text(path("out/summary.csv"))));
  ASSERT_EQ(rows.count("pinned"), 1u);
  EXPECT_EQ(rows.at("pinned")[1], "warning");
  EXPECT_EQ(rows.at("pinned")[2], "0");
  EXPECT_NE(rows.at("pinned")[3].find("warning: rotors saturated from t = 1 s for "), std::string::npos) << rows.at("pinned")[3];
  EXPECT_EQ(rows.at("calm")[1], "ok");
  EXPECT_NE(read_text(path("out/index.html")).find("1 with warnings"), std::string::npos);
}

TEST_F(BatchCli, RerunSkipsUpToDateEntriesUnlessForced) {
  manifest("  - {id: ann, scene: subs/ann/scene.yaml}\n  - {id: ben, scene: subs/ben/scene.yaml}\n",
           "{width: 64, height: 36, fps: 5, duration: 0.5, quality: draft}");
  ASSERT_EQ(batch().exit_code, 0);
  const auto ann_made = fs::last_write_time(path("out/ann/result.csv"));
  const auto ben_made = fs::last_write_time(path("out/ben/result.csv"));
  const CliRun again = batch();
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.output.find("ann: up to date"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(path("out/ann/result.csv")), ann_made);
  fs::last_write_time(path("subs/ben/scene.yaml"), ben_made + std::chrono::seconds(2));  // ben edited since
  const CliRun edited = batch();
  EXPECT_NE(edited.output.find("ann: up to date"), std::string::npos) << edited.output;
  EXPECT_NE(edited.output.find("ben: ok"), std::string::npos) << edited.output;
  EXPECT_EQ(fs::last_write_time(path("out/ann/result.csv")), ann_made);
  const CliRun forced = batch(" --force");
  EXPECT_NE(forced.output.find("ann: ok"), std::string::npos) << forced.output;
  EXPECT_NE(fs::last_write_time(path("out/ann/result.csv")), ann_made);
}

TEST_F(BatchCli, BadManifestExitsTwoBeforeAnyWork) {
  manifest("  - {id: ann, scene: subs/ann/scene.yaml}\n  - {id: ann, scene: subs/ben/scene.yaml}\n");
  const CliRun dup = batch();
  EXPECT_EQ(dup.exit_code, 2);
  EXPECT_NE(dup.output.find("rotorlab batch: error: " + path("m.yaml") + ":4: duplicate id 'ann'"), std::string::npos)
      << dup.output;
  manifest("  - {id: ann, scene: subs/ann/scene.yml}\n");
  const CliRun missing = batch();
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find(path("m.yaml") + ":3: field 'entries[0].scene': file"), std::string::npos) << missing.output;
  manifest("  - {id: ann, scene: subs/ann/scene.yaml, speed: 2}\n");
  const CliRun unknown = batch();
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find(path("m.yaml") + ":3: field 'entries[0].speed': unknown key"), std::string::npos)
      << unknown.output;
  EXPECT_FALSE(fs::exists(path("out")));  // nothing started, nothing written
}

// A re-run replaces what the entry's commands write and nothing else: a file a user put into the entry's
// folder stays, an old output the new run does not write again (its video) goes.
TEST_F(BatchCli, AReRunDeletesOnlyWhatTheBatchWrote) {
  manifest("  - {id: ben, scene: subs/ben/scene.yaml}\n");
  ASSERT_EQ(batch(" --quiet").exit_code, 0);
  ASSERT_TRUE(fs::exists(path("out/ben/video.mp4")));
  std::ofstream(path("out/ben/my_notes.txt")) << "mine\n";
  fs::create_directories(path("out/ben/my_folder"));
  // The scene goes bad: the re-run writes its row and messages, but no video.
  fs::copy_file(ROTORLAB_SOURCE_DIR "/tests/data/bad_scenes/duplicate_key.yaml", path("subs/ben/scene.yaml"),
                fs::copy_options::overwrite_existing);
  const CliRun again = batch(" --quiet --force");
  ASSERT_EQ(again.exit_code, 1) << again.output;
  EXPECT_EQ(read_text(path("out/ben/my_notes.txt")), "mine\n");
  EXPECT_TRUE(fs::is_directory(path("out/ben/my_folder")));
  EXPECT_FALSE(fs::exists(path("out/ben/video.mp4"))) << "an output of the earlier run, not written again";
  EXPECT_TRUE(fs::exists(path("out/ben/result.csv")));
  EXPECT_TRUE(testing::temporaries_in(path("out")).empty());
}

TEST_F(BatchCli, InterruptKeepsFinishedEntriesAndNoHalfOne) {
  manifest("  - {id: ann, scene: subs/ann/scene.yaml}\n  - {id: ben, scene: subs/ben/scene.yaml}\n"
           "  - {id: cat, scene: subs/ben/scene.yaml}\n",
           "{width: 96, height: 54, fps: 30, duration: 60, quality: draft}");
  // The first child to lock its folder sends SIGHUP to the batch (the stage hook's "parent" mode): the batch
  // forwards it to both running children, waits for them and exits 129 (128 + SIGHUP).
  const CliRun r = testing::run_rotorlab_signalled("batch " + path("m.yaml") + " -o " + path("out") + " --jobs 2",
                                                   "run/locked:HUP:parent");
  EXPECT_EQ(r.exit_code, 129) << r.output;
  EXPECT_TRUE(testing::temporaries_in(path("out")).empty());
  // Nothing in the folder (or no folder: it goes with the lock when nothing was written into it).
  if (fs::exists(path("out"))) {
    for (const auto& e : fs::directory_iterator(path("out"))) {
      ADD_FAILURE() << "left " << e.path() << " (no entry had finished when the signal came)";
    }
  }
  // Its children went with it: nothing still writes into the folder.
  // ("[r]" so that the shell running pgrep, whose command line holds the pattern, does not match it.)
  EXPECT_NE(std::system(("pgrep -f '[r]otorlab .*" + path("out") + "' > /dev/null").c_str()), 0);
}

}  // namespace
}  // namespace rotorlab
