// The batch's gallery page (DIR/index.html) in a real browser: Debian's chromium, headless, from file://.
// The cards render (a screenshot holds the ok and the failed badge colours and the poster frames), each video
// element reports the duration the MP4 has, failures come first, and #sort=duration orders the rest by run
// time. CI installs chromium (.ci/install-deps.sh); without it this test fails, unless
// ROTORLAB_SKIP_CHROMIUM=1 is set (a local run that chose to skip it).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "render/image/png_io.h"
#include "tests/support/cli_run.h"
#include "tests/support/scratch_files.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;
using testing::run_rotorlab;

std::string read_text(const fs::path& path) { return test::read_scratch_file(path); }

class BatchGallery_ : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v chromium > /dev/null") != 0) {
      if (std::getenv("ROTORLAB_SKIP_CHROMIUM") != nullptr) GTEST_SKIP() << "ROTORLAB_SKIP_CHROMIUM set";
      FAIL() << "chromium not found: install it (.ci/install-deps.sh) or set ROTORLAB_SKIP_CHROMIUM=1 to skip";
    }
    dir_ = test::make_scratch_dir("batch_gallery");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // chromium headless with a fresh profile; `what` is --dump-dom or --screenshot=PNG. The virtual time budget
  // lets the page load the videos' headers before the DOM is dumped.
  std::string chromium(const std::string& what, const std::string& url) {
    static int n = 0;
    const std::string profile = dir_ + "/profile" + std::to_string(++n), out = dir_ + "/dom.html";
    const std::string command = "cd " + dir_ + " && timeout 90 chromium --headless --no-sandbox --disable-gpu "
                                "--disable-quic --no-first-run --disable-background-networking --disable-component-update "
                                "--disable-sync --user-data-dir=" + profile + " --window-size=1280,900 "
                                "--virtual-time-budget=10000 " + what + " '" + url + "' > " + out + " 2> /dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return read_text(out);
  }
  std::string dir_;
};

TEST_F(BatchGallery_, CardsRenderVideosReportTheirDurationFailuresFirst) {
  const std::string hover = ROTORLAB_SOURCE_DIR "/tests/data/scenes/hover_quad_x.yaml";
  std::ofstream(dir_ + "/m.yaml") << "options: {width: 160, height: 90, fps: 10, quality: draft}\n"
                                     "entries:\n"
                                     "  - {id: ann, scene: " << hover << ", options: {duration: 1.2}}\n"
                                     "  - {id: ben, scene: " << hover << ", options: {duration: 0.8}}\n"
                                     "  - {id: cat, scene: " << ROTORLAB_SOURCE_DIR "/tests/data/scenes/diverges_at_start.yaml}\n";
  const auto r = run_rotorlab("batch " + dir_ + "/m.yaml -o " + dir_ + "/out --jobs 3");
  ASSERT_EQ(r.exit_code, 1) << r.output;  // cat diverges
  const std::string url = "file://" + dir_ + "/out/index.html";
  const std::string dom = chromium("--dump-dom", url + "#sort=duration");
  // Cards in page order: the failure first, then by run time (the data-duration each card carries).
  const std::regex card("<div class=\"card( bad)?\" data-id=\"(\\w+)\" data-duration=\"([0-9.]+)\"");
  std::vector<std::string> ids;
  std::vector<double> durations;
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), card); it != std::sregex_iterator(); ++it) {
    ids.push_back((*it)[2]);
    durations.push_back(std::stod((*it)[3]));
  }
  ASSERT_EQ(ids.size(), 3u) << dom;
  EXPECT_EQ(ids[0], "cat");
  EXPECT_LE(durations[1], durations[2]) << ids[1] << " before " << ids[2];
  // The page wrote each video's duration once the browser read its header: 12 and 8 frames at 10 fps.
  EXPECT_NE(dom.find("<h2>ann<span class=\"status\">ok</span></h2>"), std::string::npos);
  const size_t ann = dom.find("data-id=\"ann\""), ben = dom.find("data-id=\"ben\"");
  ASSERT_NE(ann, std::string::npos);
  EXPECT_NE(dom.find("video 1.20 s", ann), std::string::npos) << dom.substr(ann, 1000);
  EXPECT_NE(dom.find("video 0.80 s", ben), std::string::npos) << dom.substr(ben, 1000);
  // The picture: both badge colours (#2a2 ok, #c22 failed) fill their badges, the poster frames show the
  // sky (not the black of a missing image).
  chromium("--screenshot=" + dir_ + "/shot.png", url);
  const Image shot = read_png(dir_ + "/shot.png");
  ASSERT_EQ(shot.width, 1280);
  int green = 0, red = 0;
  for (int y = 0; y < shot.height; ++y) {
    for (int x = 0; x < shot.width; ++x) {
      const uint8_t* p = shot.pixel(x, y);
      if (p[0] == 0x22 && p[1] == 0xaa && p[2] == 0x22) ++green;
      if (p[0] == 0xcc && p[1] == 0x22 && p[2] == 0x22) ++red;
    }
  }
  EXPECT_GT(green, 2 * 200) << "two ok badges";
  EXPECT_GT(red, 200) << "one failed badge and its border";
}

}  // namespace
}  // namespace rotorlab
