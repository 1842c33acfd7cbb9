// PLplot streams: file output appears only under its final name when finished, memory output draws
// over an image in place, and an unwritable path is an error rather than PLplot's exit().
#include "plot/plplot_stream.h"

#include <gtest/gtest.h>

#include "tests/support/output_state.h"
#include <plplot.h>

#include <filesystem>

#include "render/image/png_io.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

// One folder per test: ctest runs these tests in parallel processes, and each checks that its folder
// holds no temporaries (another test's stream in the same folder would fail it).
fs::path dir() {
  const fs::path d = fs::path(ROTORLAB_BINARY_DIR) / "test_out" / "plplot_stream" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

TEST(PlplotStream, FileAppearsOnlyWhenFinished) {
  const fs::path png = dir() / "line.png";
  fs::remove(png);
  {
    PlplotStream stream("pngcairo", png.string(), 320, 200, figure_style(200));
    plvpor(0.1, 0.9, 0.1, 0.9);
    plwind(0, 1, 0, 1);
    PLFLT x[2] = {0, 1}, y[2] = {0, 1};
    plline(2, x, y);
    EXPECT_FALSE(fs::exists(png));
    stream.finish();
  }
  const Image image = read_png(png.string());
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  EXPECT_TRUE(testing::temporaries_in(png.parent_path().string()).empty());
}

TEST(PlplotStream, AbandonedStreamLeavesNoFile) {
  const fs::path svg = dir() / "abandoned.svg";
  fs::remove(svg);
  { PlplotStream stream("svgcairo", svg.string(), 320, 200, figure_style(200)); }
  EXPECT_FALSE(fs::exists(svg));
  EXPECT_TRUE(testing::temporaries_in(svg.parent_path().string()).empty());
}

TEST(PlplotStream, UnwritablePathThrows) {
  EXPECT_THROW(PlplotStream("pngcairo", "/nonexistent/dir/x.png", 100, 100, figure_style(100)), std::runtime_error);
}

TEST(PlplotStream, MemoryOutputDrawsOverTheImage) {
  // A green image; a black filled square over the middle of it must keep green corners.
  Image image(100, 80);
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = 0;
    image.rgba[i + 1] = 200;
    image.rgba[i + 2] = 0;
    image.rgba[i + 3] = 255;
  }
  {
    PlplotStream stream(image, panel_style(80));
    plvpor(0.0, 1.0, 0.0, 1.0);
    plwind(0, 1, 0, 1);
    plcol0(kColorInk);
    PLFLT x[4] = {0.25, 0.75, 0.75, 0.25}, y[4] = {0.25, 0.25, 0.75, 0.75};
    plfill(4, x, y);
    stream.finish();
  }
  EXPECT_EQ(image.pixel(2, 2)[1], 200);
  EXPECT_EQ(image.pixel(97, 77)[1], 200);
  const uint8_t* centre = image.pixel(50, 40);
  EXPECT_LT(centre[0] + centre[1] + centre[2], 100);  // the style's ink (25, 25, 25)
}

}  // namespace
}  // namespace rotorlab
