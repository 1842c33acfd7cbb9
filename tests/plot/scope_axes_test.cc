// decimate_min_max keeps peaks, scope_y_range pads flat signals; draw_scope: the plot area sits inside the
// given frame with room for labels, the curves land inside the plot area at the right place, and the
// static layer has no curves.
#include "plot/scope_axes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "plot/plplot_stream.h"
#include "tests/support/svg_text.h"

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

TEST(ScopeAxes, AxisUnitPicksTheSiPrefixWherePlplotWouldPrintAnExponent) {
  // Torques of a few mN m: 2e-3 N m is 2 mN m.
  const AxisUnit torque = axis_unit(-2e-3, 2e-3, "N\u00b7m");
  EXPECT_DOUBLE_EQ(torque.factor, 1e3);
  EXPECT_EQ(torque.unit, "mN\u00b7m");
  const AxisUnit small = axis_unit(0.0, 4e-5, "m");  // 40 um
  EXPECT_DOUBLE_EQ(small.factor, 1e6);
  EXPECT_EQ(small.unit, "\u00b5m");
  const AxisUnit big = axis_unit(0.0, 2.5e4, "N");  // 25 kN
  EXPECT_DOUBLE_EQ(big.factor, 1e-3);
  EXPECT_EQ(big.unit, "kN");
  // PLplot labels 0.1 .. 9999 plainly: no prefix there (a metre stays a metre, 1500 rad/s stays).
  for (double largest : {0.1, 0.3, 1.0, 1500.0, 9999.0}) {
    const AxisUnit plain = axis_unit(0.0, largest, "m");
    EXPECT_EQ(plain.factor, 1.0) << largest;
    EXPECT_EQ(plain.unit, "m") << largest;
  }
  // Degrees take no SI prefix: the power of ten goes into the unit (PLplot superscript escapes).
  const AxisUnit deg = axis_unit(-0.02, 0.01, "deg");
  EXPECT_DOUBLE_EQ(deg.factor, 1e3);
  EXPECT_EQ(deg.unit, "10#u-3#d deg");
}

TEST(ScopeAxes, ApplyAxisUnitScalesValuesLimitsAndLabel) {
  ScopeData d;
  d.y_label = "torque [N\u00b7m]";
  d.t_s = {0.0, 1.0};
  d.series.push_back({"tau_x", {2e-3, -1e-3}, 0, LineKind::kSolid});
  d.limits.push_back({"limits", 3e-3});
  EXPECT_DOUBLE_EQ(apply_axis_unit(&d), 1e3);
  EXPECT_EQ(d.y_label, "torque [mN\u00b7m]");
  EXPECT_NEAR(d.series[0].y[0], 2.0, 1e-12);
  EXPECT_NEAR(d.series[0].y[1], -1.0, 1e-12);
  EXPECT_NEAR(d.limits[0].y, 3.0, 1e-12);
  // A flat signal keeps its relative span: its flat span is scaled with it.
  EXPECT_DOUBLE_EQ(d.flat_span, 1.0);
}

// What PLplot itself writes: the tick labels of an SVG figure, over magnitudes from 3e-7 to 3e6, never
// carry the "(x10" exponent once apply_axis_unit has run, and the unit shows the prefix. (The flat span
// is made tiny so the smallest signals set the axis themselves.)
TEST(ScopeAxes, NoPlplotExponentOnAnyScale) {
  const std::filesystem::path dir = std::filesystem::path(ROTORLAB_BINARY_DIR) / "test_out" / "scope_axes";
  std::filesystem::create_directories(dir);
  const std::vector<std::pair<double, std::string>> cases = {
      {3e-7, "[nN\u00b7m]"}, {2e-5, "[\u00b5N\u00b7m]"}, {4e-3, "[mN\u00b7m]"}, {0.05, "[mN\u00b7m]"},
      {0.09, "[mN\u00b7m]"}, {0.3, "[N\u00b7m]"}, {800.0, "[N\u00b7m]"}, {2e4, "[kN\u00b7m]"}, {3e6, "[MN\u00b7m]"}};
  for (const auto& [largest, unit] : cases) {
    ScopeData d = diagonal();
    d.y_label = "torque [N\u00b7m]";
    d.series[0].y = {-0.4 * largest, largest};
    d.flat_span = 1e-12;
    apply_axis_unit(&d);
    const std::string path = (dir / "scale.svg").string();
    {
      PlplotStream stream("svg", path, 800, 450, figure_style(450));
      draw_scope(stream, d, {0, 0, 800, 450}, 0.0, 1.0, true);
      stream.finish();
    }
    const std::string text = testing::svg_text(path);
    EXPECT_EQ(text.find("x10"), std::string::npos) << largest << ": " << text;
    EXPECT_NE(text.find("torque " + unit), std::string::npos) << largest << ": " << text;
  }
}

// A reference equal to its state is drawn over it in a darker shade of the same colour: without it the
// dashed line would hide under the solid one.
TEST(ScopeAxes, ReferenceUnderItsStateStillShows) {
  auto dark_pixels = [](bool with_reference) {
    ScopeData d = diagonal();
    if (with_reference) d.series.push_back({"", d.series[0].y, 0, LineKind::kDashed});
    d.dashed_label = "reference";
    Image image(600, 400);
    std::fill(image.rgba.begin(), image.rgba.end(), 255);
    {
      PlplotStream stream(image, figure_style(400));
      draw_scope(stream, d, {0, 0, 600, 400}, 0.0, 1.0, true);
      stream.finish();
    }
    // The blue's dark shade, 0.55 x (0, 114, 178) = (0, 63, 98), within a few levels (antialiasing).
    long n = 0;
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
      if (image.rgba[i] < 12 && std::abs(image.rgba[i + 1] - 63) < 12 && std::abs(image.rgba[i + 2] - 98) < 12) ++n;
    }
    return n;
  };
  EXPECT_EQ(dark_pixels(false), 0);
  // The diagonal is about 540 px long in the plot area; the dark dashes (about 60 % of it, about 1 px
  // wide after antialiasing) leave well over 100 pixels of that shade.
  EXPECT_GT(dark_pixels(true), 120);
}

// Video panels: a time-axis label and a legend that says in words what the dashed lines are.
TEST(ScopeAxes, PanelsLabelTheTimeAxisAndTheDashedLines) {
  const std::filesystem::path dir = std::filesystem::path(ROTORLAB_BINARY_DIR) / "test_out" / "scope_axes";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "panel.svg").string();
  ScopeData d = diagonal();
  d.series.push_back({"", {0.0, 1.0}, 0, LineKind::kDashed});
  d.dashed_label = "reference";
  {
    PlplotStream stream("svg", path, 420, 240, panel_style(240));
    draw_scope(stream, d, {0, 0, 420, 240}, 0.0, 1.0, true);
    stream.finish();
  }
  const std::string text = testing::svg_text(path);
  EXPECT_NE(text.find("t [s]"), std::string::npos) << text;
  // The legend: the series, then the dashed lines named in words (beside a dashed sample line).
  EXPECT_NE(text.find("v | reference"), std::string::npos) << text;
  EXPECT_EQ(text.find("- -"), std::string::npos) << text;
}

}  // namespace
}  // namespace rotorlab
