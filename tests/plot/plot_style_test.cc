// The shared look: type and lines scale with the axes height within readable bounds, and the palette
// has distinct colours for every series index the groups use.
#include "plot/plot_style.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

namespace rotorlab {
namespace {

TEST(PlotStyle, TypeScalesWithHeightAndStaysReadable) {
  EXPECT_DOUBLE_EQ(figure_style(900).char_height_px, 25.0);  // 900 / 36
  EXPECT_DOUBLE_EQ(figure_style(100).char_height_px, 12.0);  // lower clamp
  EXPECT_DOUBLE_EQ(figure_style(5000).char_height_px, 26.0); // upper clamp
  EXPECT_LT(panel_style(240).char_height_px, figure_style(900).char_height_px);
  EXPECT_TRUE(panel_style(240).compact);
  EXPECT_FALSE(figure_style(900).compact);
}

TEST(PlotStyle, PaletteColoursAreDistinctAndNotTheBackground) {
  const PlotStyle s = figure_style(900);
  ASSERT_EQ(s.series.size(), 12u);
  std::set<std::tuple<int, int, int>> seen;
  for (const Rgb& c : s.series) {
    seen.insert({c.r, c.g, c.b});
    EXPECT_FALSE(c.r > 230 && c.g > 230 && c.b > 230);  // would vanish on the white background
  }
  EXPECT_EQ(seen.size(), s.series.size());
}

}  // namespace
}  // namespace rotorlab
