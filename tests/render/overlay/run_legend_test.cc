// The legend of several runs: each run's swatch in its colour, in the top-right corner of the view (overlay)
// or of its own pane (split); run colours distinct.
#include "render/overlay/run_legend.h"

#include <gtest/gtest.h>

namespace rotorlab {
namespace {

struct Found {
  int count = 0, min_x = 1 << 20, max_x = -1, min_y = 1 << 20, max_y = -1;
};

// Pixels of exactly this colour (swatches are opaque, so their colour is exact).
Found pixels_of(const Image& im, const Eigen::Vector3d& rgb) {
  Found f;
  const auto byte = [](double v) { return static_cast<int>(v * 255.0 + 0.5); };
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      const uint8_t* p = im.pixel(x, y);
      if (p[0] != byte(rgb.x()) || p[1] != byte(rgb.y()) || p[2] != byte(rgb.z())) continue;
      ++f.count;
      f.min_x = std::min(f.min_x, x), f.max_x = std::max(f.max_x, x);
      f.min_y = std::min(f.min_y, y), f.max_y = std::max(f.max_y, y);
    }
  }
  return f;
}

Image black(int w, int h) {
  Image im(w, h);
  for (size_t i = 0; i < im.rgba.size(); i += 4) im.rgba[i + 3] = 255;
  return im;
}

TEST(RunLegend, RunColoursAreDistinct) {
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = i + 1; j < 4; ++j) EXPECT_GT((run_color(i) - run_color(j)).norm(), 0.3) << i << " " << j;
  }
}

TEST(RunLegend, OverlaySwatchesStackInTheTopRightCorner) {
  Image frame = black(640, 360);
  const RunLegend legend({{"cascade_pid", run_color(0)}, {"geometric", run_color(1)}}, {});
  legend.draw(0.0, frame);
  const Found a = pixels_of(frame, run_color(0)), b = pixels_of(frame, run_color(1));
  ASSERT_GT(a.count, 20);
  ASSERT_GT(b.count, 20);
  EXPECT_GT(a.min_x, 320);   // right half
  EXPECT_LT(a.max_y, 90);    // top quarter
  EXPECT_LT(a.max_y, b.min_y);  // second run below the first
  EXPECT_EQ(a.min_x, b.min_x);  // in one column
}

TEST(RunLegend, SplitPutsEachLabelInItsOwnPane) {
  Image frame = black(640, 360);
  const std::vector<PixelRect> panes = {{0, 0, 320, 360}, {320, 0, 320, 360}};
  const RunLegend legend({{"A", run_color(0)}, {"B", run_color(1)}}, panes);
  legend.draw(0.0, frame);
  const Found a = pixels_of(frame, run_color(0)), b = pixels_of(frame, run_color(1));
  ASSERT_GT(a.count, 20);
  ASSERT_GT(b.count, 20);
  EXPECT_LT(a.max_x, 320);
  EXPECT_GT(a.min_x, 160);
  EXPECT_GT(b.min_x, 480);
  EXPECT_EQ(a.min_y, b.min_y);
}

}  // namespace
}  // namespace rotorlab
