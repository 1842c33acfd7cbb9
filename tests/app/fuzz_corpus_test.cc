// The fuzzers' inputs in the ordinary build: every committed seed (tests/fuzz/corpus/<harness>/) and every
// input a fuzzer once crashed on (tests/fuzz/regressions/<harness>/, each fixed since) goes through the
// same reader as its harness (tests/fuzz/*.cc) and must give a result or an InputError naming the file.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/batch/batch_manifest.h"
#include "app/scene_loading.h"
#include "core/input_error.h"
#include "render/image/png_io.h"
#include "render/mesh/mesh.h"
#include "tests/fuzz/tune_edit_check.h"
#include "tests/support/scratch_files.h"
#include "trajectory/trajectory_schema_file.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> inputs_of(const std::string& harness) {
  std::vector<std::string> paths;
  for (const char* root : {"tests/fuzz/corpus/", "tests/fuzz/regressions/"}) {
    const fs::path dir = fs::path(root) / harness;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) paths.push_back(e.path().string());
  }
  return paths;
}

// Returns how many inputs were read without error; fails the test for any other outcome.
int read_all(const std::string& harness, const std::function<void(const std::string&)>& read) {
  int accepted = 0;
  for (const std::string& path : inputs_of(harness)) {
    try {
      read(path);
      ++accepted;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  return accepted;
}

TEST(FuzzCorpus, SceneInputsLoadOrNameTheirFile) {
  ::testing::internal::CaptureStderr();  // floor warnings
  const int accepted = read_all("scene", [](const std::string& p) { load_checked_scene(p, "test"); });
  ::testing::internal::GetCapturedStderr();
  EXPECT_GE(accepted, 10);  // the shipped scenes among the seeds
}

TEST(FuzzCorpus, TrajectoryCsvInputsReadOrNameTheirFile) {
  EXPECT_GE(read_all("trajectory_csv", [](const std::string& p) { TrajectoryTable::read_csv(p); }), 4);
}

TEST(FuzzCorpus, TrajectorySchemaInputsReadOrNameTheirFile) {
  // As the harness reads them: the text against the header t, x, heading.
  const int accepted = read_all("trajectory_schema", [](const std::string& p) {
    read_schema_file(p, {"t", "x", "heading"}, "fuzz.csv");
  });
  EXPECT_GE(accepted, 2);  // valid.json, minimal_by_hand.json
}

// tune's text edit on every seed, with every subset of the gains of one run (tests/fuzz/tune_edit_check.h):
// refused, or the old document with exactly the new gains. The seeds a user writes must be edited, those
// it cannot edit safely refused.
TEST(FuzzCorpus, TuneEditInputsAreEditedExactlyOrRefused) {
  std::map<std::string, int> edited;  // seed name -> subsets edited (of 64)
  for (const std::string& path : inputs_of("tune_edit")) {
    const std::string text = test::read_scratch_file(path);
    int& count = edited[fs::path(path).filename().string()];
    for (uint32_t pick = 0; pick < 64; ++pick) {
      try {
        count += fuzz::check_tune_edit(text, pick) ? 1 : 0;
      } catch (const std::logic_error& e) {
        ADD_FAILURE() << path << " pick " << pick << ": " << e.what();
      }
    }
  }
  for (const char* seed : {"bom_planar.yaml", "crlf_planar.yaml", "exercises_planar_b_pitch.yaml", "scenes_default.yaml",
                           "block_lists.yaml", "flow_multiline.yaml", "bom_crlf_cascade.yaml", "utf8_before.yaml",
                           "empty_controller_no_newline.yaml"}) {
    EXPECT_EQ(edited[seed], 64) << seed;
  }
  EXPECT_EQ(edited["second_document.yaml"], 0);  // the loader refuses it
  EXPECT_LT(edited["anchors.yaml"], 64);         // editing rate.kp would change attitude.kp
  EXPECT_LT(edited["document_end.yaml"], 64);    // a section appended after `...` would be a second document
}

TEST(FuzzCorpus, PngInputsReadOrNameTheirFile) {
  // Every seed is a valid PNG (grey, palette + tRNS, 16-bit, RGBA, interlaced, a rendered one).
  EXPECT_GE(read_all("png", [](const std::string& p) { read_png(p); }), 6);
}

TEST(FuzzCorpus, BatchManifestInputsLoadOrNameTheirFile) {
  // The seeds refer to files that are not there (or are no regular files): each names its manifest.
  read_all("batch_manifest", [](const std::string& p) { load_batch_manifest(p); });
}

// The mesh seeds as the harness reads them: the first byte picks the extension, the rest is the file.
TEST(FuzzCorpus, MeshInputsLoadOrNameTheirFile) {
  const std::string dir = test::make_scratch_dir("fuzz_corpus_mesh");
  int accepted = 0, refused = 0;
  for (const std::string& seed : inputs_of("mesh")) {
    const std::string bytes = test::read_scratch_file(seed);
    ASSERT_FALSE(bytes.empty()) << seed;
    const char* ext = bytes[0] == 'g' ? ".gltf" : bytes[0] == 'b' ? ".glb" : bytes[0] == 'o' ? ".obj" : ".stl";
    const std::string path = test::write_scratch_file(dir, fs::path(seed).stem().string() + ext, bytes.substr(1));
    try {
      const MeshData mesh = load_mesh_within(path, 100'000, 100'000);
      EXPECT_FALSE(mesh.indices.empty()) << seed;
      ++accepted;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      ++refused;
    }
  }
  EXPECT_EQ(accepted, 4);  // triangle_reused.gltf, triangle.glb, quad.obj, triangle.stl
  EXPECT_EQ(refused, 10);  // the 2^26-instance DAG, the cycle, a DAG without vertex data, a malformed STL,
                           // a .gltf holding another format's header, a .gltf holding OBJ lines, a 2^26 DAG
                           // with invalid UTF-8, two .glb whose chunk runs past the file (one stating a
                           // length of 0), an OBJ whose only line is a long line statement without vertices
}

// The PNG seeds were written (by a Python script, zlib) with these pixels: each colour type must decode
// to them as 8-bit RGBA.
TEST(FuzzCorpus, PngSeedsDecodeToThePixelsTheyWereWrittenWith) {
  auto rgba = [](const Image& image, int x, int y) {
    const uint8_t* p = image.pixel(x, y);
    return std::vector<int>{p[0], p[1], p[2], p[3]};
  };
  const std::string dir = "tests/fuzz/corpus/png/";
  const Image interlaced = read_png(dir + "interlaced_3x3.png");  // Adam7, pixel (x, y) = (80x, 80y, 100)
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) EXPECT_EQ(rgba(interlaced, x, y), (std::vector<int>{80 * x, 80 * y, 100, 255}));
  }
  const Image palette = read_png(dir + "palette_trns_2x2.png");  // index 0 red, alpha 128 (tRNS); 1 blue
  EXPECT_EQ(rgba(palette, 0, 0), (std::vector<int>{255, 0, 0, 128}));
  EXPECT_EQ(rgba(palette, 1, 0), (std::vector<int>{0, 0, 255, 255}));
  const Image deep = read_png(dir + "rgb16_2x2.png");  // 16-bit big-endian samples 0x0001, 0x0203, ...: high bytes
  EXPECT_EQ(rgba(deep, 0, 0), (std::vector<int>{0, 2, 4, 255}));
  EXPECT_EQ(rgba(deep, 1, 1), (std::vector<int>{18, 20, 22, 255}));
  const Image grey = read_png(dir + "gray_3x2.png");  // 0, 128, 255 in each row
  EXPECT_EQ(rgba(grey, 1, 1), (std::vector<int>{128, 128, 128, 255}));
}

}  // namespace
}  // namespace rotorlab
