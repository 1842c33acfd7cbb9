// The batch manifest (app/batch/batch_manifest.h): entries, globs, shared options, and every bad manifest refused
// with its file:line before any work.
#include "app/batch/batch_manifest.h"

#include <gtest/gtest.h>
#include "tests/support/scratch_files.h"
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "app/batch/batch_entry.h"
#include "core/input_error.h"
#include "tests/support/in_process.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

class BatchManifest_ : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_scratch_dir("batch_manifest");
    for (const char* who : {"ann", "ben", "cat"}) fs::create_directories(fs::path(dir_) / "subs" / who);
    touch("subs/ann/scene.yaml");
    touch("subs/ben/scene.yaml");  // cat has none
    touch("flight.csv");
    touch("quad.yaml");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void touch(const std::string& rel) { std::ofstream(fs::path(dir_) / rel) << "x\n"; }
  std::string write(const std::string& yaml) {
    const std::string path = (fs::path(dir_) / "m.yaml").string();
    std::ofstream(path) << yaml;
    return path;
  }
  std::string error_of(const std::string& yaml) {
    const std::string path = write(yaml);
    try {
      load_batch_manifest(path);
    } catch (const InputError& e) {
      std::string m = e.what();
      for (size_t at; (at = m.find(path)) != std::string::npos;) m.replace(at, path.size(), "M");
      return m;
    }
    return "no error";
  }
  std::string dir_;
};

TEST_F(BatchManifest_, EntriesGlobsAndOptions) {
  const BatchManifest m = load_batch_manifest(write(
      "options: {width: 320, height: 180, duration: 2, no-hud: true}\n"
      "entries:\n"
      "  - {id: solo, scene: quad.yaml, options: {camera: top, width: 640}}\n"
      "  - {id: csv, trajectory: flight.csv, scene: quad.yaml}\n"
      "  - glob: subs/*/scene.yaml\n"));
  ASSERT_EQ(m.entries.size(), 5u);
  EXPECT_EQ(m.entries[0].id, "solo");
  EXPECT_EQ(m.entries[0].scene, (fs::path(dir_) / "quad.yaml").string());
  // The entry's own options replace the shared ones they name.
  const std::vector<std::string> solo = {"--width", "640", "--height", "180", "--duration", "2", "--no-hud",
                                         "--camera", "top"};
  EXPECT_EQ(m.entries[0].options, solo);
  // A trajectory has nothing to simulate: the scene-only options are left out for it.
  const std::vector<std::string> csv = {"--width", "320", "--height", "180", "--no-hud"};
  EXPECT_EQ(m.entries[1].options, csv);
  EXPECT_FALSE(m.entries[1].is_scene());
  // The folder wildcard lists every folder (sorted), cat's missing scene included: its row fails later.
  EXPECT_EQ(m.entries[2].id, "ann");
  EXPECT_EQ(m.entries[3].id, "ben");
  EXPECT_EQ(m.entries[4].id, "cat");
  EXPECT_EQ(m.entries[4].scene, (fs::path(dir_) / "subs/cat/scene.yaml").string());
  EXPECT_EQ(m.entries[4].where, (fs::path(dir_) / "m.yaml").string() + ":5");
}

// The gallery's heading: the manifest's own title, else its folder's name (never "manifest.yaml").
TEST_F(BatchManifest_, GalleryTitleIsTheManifestsTitleElseItsFolder) {
  const std::string with = write("title: 'Exercise 3: PD hover'\nentries:\n  - {id: a, scene: quad.yaml}\n");
  EXPECT_EQ(batch_gallery_title(load_batch_manifest(with)), "Exercise 3: PD hover");
  const std::string without = write("entries:\n  - {id: a, scene: quad.yaml}\n");
  EXPECT_EQ(batch_gallery_title(load_batch_manifest(without)), fs::path(dir_).filename().string());
  EXPECT_EQ(batch_gallery_title(load_batch_manifest("scenes/class/manifest.yaml")), "class");
  EXPECT_NE(error_of("title: [a]\nentries:\n  - {id: a, scene: quad.yaml}\n").find("M:1: field 'title'"), std::string::npos);
}

TEST_F(BatchManifest_, FileGlobNamesEntriesByStem) {
  touch("subs/ann/a1.csv");
  touch("subs/ann/a2.csv");
  const BatchManifest m =
      load_batch_manifest(write("entries:\n  - {glob: 'subs/ann/*.csv', kind: trajectory, scene: quad.yaml}\n"));
  ASSERT_EQ(m.entries.size(), 2u);
  EXPECT_EQ(m.entries[0].id, "a1");
  EXPECT_EQ(m.entries[1].trajectory, (fs::path(dir_) / "subs/ann/a2.csv").string());
  EXPECT_EQ(m.entries[1].scene, (fs::path(dir_) / "quad.yaml").string());
}

TEST_F(BatchManifest_, BadManifestsNameFileAndLine) {
  // options as a list, not a map (a fuzzer's find): the line and what is allowed, not a yaml-cpp exception.
  EXPECT_EQ(error_of("options:\n  - width\nentries:\n  - {id: a, scene: quad.yaml}\n"),
            "M:2: field 'options': options are a map of option: value, as on the command line");
  EXPECT_EQ(error_of("entries:\n  - {id: a, scene: quad.yaml}\n  - {id: b, scene: nope.yaml}\n"),
            "M:3: field 'entries[1].scene': file '" + (fs::path(dir_) / "nope.yaml").string() +
                "' not found (paths are relative to the manifest's folder)");
  EXPECT_EQ(error_of("entries:\n  - {id: a, scene: quad.yaml}\n  - {id: a, trajectory: flight.csv}\n"),
            "M:3: duplicate id 'a' (first at M:2); each entry needs its own id, it names the entry's folder");
  EXPECT_NE(error_of("entries:\n  - {id: a, scene: quad.yaml, colour: red}\n")
                .find("M:2: field 'entries[0].colour': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("option: {}\nentries:\n  - {id: a, scene: quad.yaml}\n").find("M:1: field 'option': unknown key; "
                                                                                    "did you mean 'options'?"),
            std::string::npos);
  EXPECT_NE(error_of("options:\n  width: 161\nentries:\n  - {id: a, scene: quad.yaml}\n").find("M:2: field 'options': "),
            std::string::npos);
  EXPECT_NE(error_of("options: {zoom: 2}\nentries:\n  - {id: a, scene: quad.yaml}\n").find("'options.zoom': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("entries:\n  - {glob: 'nothing/*/scene.yaml'}\n").find("M:2: field 'entries[0].glob': '"),
            std::string::npos);
  EXPECT_NE(error_of("entries:\n  - {id: ../up, scene: quad.yaml}\n").find("M:2: field 'entries[0].id': '../up' is not a "
                                                                         "folder name"),
            std::string::npos);
  EXPECT_NE(error_of("entries: []\n").find("M:1: field 'entries': the manifest lists no entries"), std::string::npos);
  EXPECT_NE(error_of("entries:\n  - {id: a}\n").find("give scene: SCENE.yaml or trajectory: CSV"), std::string::npos);
  EXPECT_NE(error_of("entries: [\n").find("M:"), std::string::npos);  // a YAML syntax error
}

TEST(BatchIds, FolderNamesOnly) {
  EXPECT_TRUE(is_valid_batch_id("s1234567_Ann-Lee.v2"));
  for (const char* bad : {"", ".", "..", ".hidden", "a/b", "a b", "<script>", "slurm", "index.html", "summary.csv",
                          "x.tmp.1.abc"}) EXPECT_FALSE(is_valid_batch_id(bad)) << bad;
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

// The example class (scenes/class/): four submissions found by the glob, each behaving as its comment says
// when simulated alone (alice and bob fly, carol's typo is refused with its line, dave warns), and the cards'
// titles (id, then the scene's render.title).
TEST(ExampleClass, FourSubmissionsThatFlyFailToLoadAndWarn) {
  const BatchManifest m = load_batch_manifest("scenes/class/manifest.yaml");
  std::vector<std::string> ids;
  for (const BatchEntry& e : m.entries) ids.push_back(e.id);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<std::string>{"alice", "bob", "carol", "dave"}));
  for (const BatchEntry& e : m.entries) {
    const std::string out = test::scratch_path("example_class_" + e.id);
    const test::Captured r = test::run_in_process({"simulate", e.scene, "-o", out});
    if (e.id == "carol") {
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_NE(r.err.find("scene.yaml:6: field 'controller.kp_positon': unknown key"), std::string::npos) << r.err;
    } else {
      EXPECT_EQ(r.exit_code, 0) << e.id << ": " << r.err;
      const bool warned = r.err.find(": warning: ") != std::string::npos;
      EXPECT_EQ(warned, e.id == "dave") << e.id << ": " << r.err;
    }
  }
  const auto dave = std::find_if(m.entries.begin(), m.entries.end(), [](const BatchEntry& e) { return e.id == "dave"; });
  ASSERT_NE(dave, m.entries.end());
  EXPECT_EQ(card_title(*dave), "dave: PD hover, stiff attitude");
}

}  // namespace
}  // namespace rotorlab
