// decimate_min_max keeps peaks, scope_y_range pads flat signals; draw_scope: the plot area sits inside the
// given frame with room for labels, the curves land inside the plot area at the right place, and the
// static layer has no curves.
#include "plot/scope_axes.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "plot/plplot_stream.h"

namespace rotorlab {
namespace {

// A diagonal from (0, 0) to (1, 1) in the first palette colour (Okabe-Ito blue 0, 114, 178).
ScopeData diagonal() {
  ScopeData d;
  d.name = "test";
  d.title = "Test";
  d.y_label = "value [m]";
  d.t_s = {0.0, 1.0};
  d.series.push_back({"v", {0.0, 1.0}, 0, LineKind::kSolid});
  return d;
}

bool is_blue(const uint8_t* p) { return std::abs(p[0] - 0) < 50 && std::abs(p[1] - 114) < 50 && std::abs(p[2] - 178) < 50; }

Image draw(bool curves, PixelRect* area) {
  Image image(600, 400);
  std::fill(image.rgba.begin(), image.rgba.end(), 255);
  PlplotStream stream(image, figure_style(400));
  *area = draw_scope(stream, diagonal(), {0, 0, 600, 400}, 0.0, 1.0, curves);
  stream.finish();
  return image;
}

TEST(ScopeAxes, FlatSignalStillGetsAYRange) {
  ScopeData d;
  d.series.push_back({"x", {2.0, 2.0}, 0, LineKind::kSolid});
  double lo = 0, hi = 0;
  scope_y_range(d, &lo, &hi);
  EXPECT_LT(lo, 2.0);
  EXPECT_GT(hi, 2.0);
}

TEST(ScopeAxes, DecimationKeepsPeaksAndOrder) {
  // 100 000 samples of a flat line with one spike at sample 54 321 and a dip at 70 000.
  std::vector<double> t(100000), y(100000, 1.0);
  for (size_t i = 0; i < t.size(); ++i) t[i] = 0.001 * static_cast<double>(i);
  y[54321] = 9.0;
  y[70000] = -3.0;
  std::vector<double> td, yd;
  decimate_min_max(t, y, 500, &td, &yd);
  ASSERT_EQ(td.size(), 1000u);
  EXPECT_EQ(*std::max_element(yd.begin(), yd.end()), 9.0);
  EXPECT_EQ(*std::min_element(yd.begin(), yd.end()), -3.0);
  EXPECT_TRUE(std::is_sorted(td.begin(), td.end()));
  EXPECT_NE(std::find(td.begin(), td.end(), t[54321]), td.end());
  // Short series are kept as they are.
  decimate_min_max({0, 1, 2}, {5, 6, 7}, 500, &td, &yd);
  EXPECT_EQ(yd, (std::vector<double>{5, 6, 7}));
}

TEST(ScopeAxes, PlotAreaLeavesRoomForLabels) {
  PixelRect area;
  draw(true, &area);
  EXPECT_GT(area.x, 50);            // tick labels and y label on the left
  EXPECT_GT(area.y, 20);            // title and legend on top
  EXPECT_LT(area.x + area.width, 600);
  EXPECT_LT(area.y + area.height, 400 - 30);  // tick labels and "time [s]" below
}

TEST(ScopeAxes, CurveRunsCornerToCornerOfThePlotArea) {
  PixelRect area;
  const Image image = draw(true, &area);
  // The line y = t, whose y range is padded by 6 % of the span each side: at t = 0.5 the curve is at
  // mid-height of the plot area.
  const int x = area.x + area.width / 2;
  int hits = 0, sum_y = 0;
  for (int y = area.y; y < area.y + area.height; ++y) {
    if (is_blue(image.pixel(x, y))) {
      ++hits;
      sum_y += y;
    }
  }
  ASSERT_GT(hits, 0);
  EXPECT_NEAR(static_cast<double>(sum_y) / hits, area.y + area.height / 2.0, 3.0);
}

TEST(ScopeAxes, StaticLayerHasNoCurve) {
  PixelRect area;
  const Image image = draw(false, &area);
  long blue = 0;
  for (int y = area.y + 2; y < area.y + area.height - 2; ++y) {
    for (int x = area.x + 2; x < area.x + area.width - 2; ++x) blue += is_blue(image.pixel(x, y));
  }
  EXPECT_EQ(blue, 0);
}

TEST(ScopeAxes, FrameTooSmallKeepsTheAreaInside) {
  Image image(40, 30);
  PlplotStream stream(image, figure_style(30));
  const PixelRect area = draw_scope(stream, diagonal(), {0, 0, 40, 30}, 0.0, 1.0, true);
  stream.finish();
  EXPECT_GE(area.x, 0);
  EXPECT_GE(area.y, 0);
  EXPECT_LE(area.x + area.width, 40);
  EXPECT_LE(area.y + area.height, 30);
}

}  // namespace
}  // namespace rotorlab
