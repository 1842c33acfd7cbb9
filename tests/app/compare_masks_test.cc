// compare --mask / --view-only: masked pixels never count, the allowed fraction is of the compared pixels,
// and --view-only leaves out the panels column and the HUD box where render puts them.
#include "app/compare_masks.h"

#include <gtest/gtest.h>
#include "tests/support/scratch_files.h"
#include <unistd.h>

#include <string>
#include <vector>

#include "core/input_error.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {
namespace {

// 40x30 grey images; B has `n` pixels of row 0, from x0 on, changed by 100.
std::pair<Image, Image> images_differing_at(int x0, int n) {
  Image a(40, 30);
  for (auto& v : a.rgba) v = 120;
  Image b = a;
  for (int x = x0; x < x0 + n; ++x) b.pixel(x, 0)[0] = 220;
  return {a, b};
}

TEST(CompareMasks, MaskedDifferencesDoNotCount) {
  const auto [a, b] = images_differing_at(0, 10);  // 10 pixels inside the left half
  CompareOptions o;
  o.max_fraction = 0.0;
  EXPECT_FALSE(compare_masked(a, b, {}, o).matches);
  const MaskedCompare m = compare_masked(a, b, {{0, 0, 20, 30}}, o);
  EXPECT_TRUE(m.matches);
  EXPECT_EQ(m.differing_pixels, 0);
  EXPECT_EQ(m.compared_pixels, 600);
}

TEST(CompareMasks, FractionIsOfTheComparedPixels) {
  const auto [a, b] = images_differing_at(25, 10);  // 10 pixels in the right half, which is compared
  CompareOptions o;
  o.max_fraction = 0.01;
  EXPECT_TRUE(compare_masked(a, b, {}, o).matches);  // 10 / 1200 = 0.83 %
  const MaskedCompare m = compare_masked(a, b, {{0, 0, 20, 30}}, o);
  EXPECT_EQ(m.differing_pixels, 10);
  EXPECT_NEAR(m.differing_fraction, 10.0 / 600.0, 1e-15);  // 1.67 % of the half compared
  EXPECT_FALSE(m.matches);
}

TEST(CompareMasks, OverlappingMasksCountEachPixelOnce) {
  const auto [a, b] = images_differing_at(0, 1);
  EXPECT_EQ(compare_masked(a, b, {{0, 0, 20, 30}, {10, 0, 20, 30}}, {}).compared_pixels, 40 * 30 - 30 * 30);
}

TEST(CompareMasks, MaskOptionIsCheckedAndRepeatable) {
  const std::vector<PixelRect> m = compare_masks({"--mask", "1,2,3,4", "--mask", "0,0,5,5"}, 40, 30);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].x, 1);
  EXPECT_EQ(m[0].height, 4);
  for (const char* bad : {"1,2,3", "1,2,3,0", "-1,0,2,2", "a,b,c,d", "1,2,3,4,5"}) {
    EXPECT_THROW(compare_masks({"--mask", bad}, 40, 30), InputError) << bad;
  }
  EXPECT_THROW(compare_masks({"--view-only"}, 40, 30), InputError);  // needs --trajectory
  EXPECT_THROW(compare_masks({"--panels", "right"}, 40, 30), InputError);  // only with --view-only
}

TEST(CompareMasks, ViewOnlyLeavesOutThePanelsColumnAndTheHudBox) {
  TrajectoryTable t({"t", "x", "y", "z", "qw", "qx", "qy", "qz", "w1", "w2", "w3", "w4"});
  for (int i = 0; i <= 100; ++i) t.append({0.01 * i, 0, 0, 1, 1, 0, 0, 0, 400, 400, 400, 400});
  const std::string csv = test::scratch_path("compare_masks.csv");
  t.write_csv(csv);
  const std::vector<PixelRect> m = compare_masks({"--view-only", "--trajectory", csv, "--panels", "right:rotors@0.3"}, 640, 360);
  ASSERT_EQ(m.size(), 2u);
  // The panels: a full-height column at the right edge, about 30 % of the width.
  EXPECT_EQ(m[0].x + m[0].width, 640);
  EXPECT_EQ(m[0].y, 0);
  EXPECT_EQ(m[0].height, 360);
  EXPECT_NEAR(m[0].width, 0.3 * 640, 8);
  // The HUD: top-left, 2.5 % of the height in (render/overlay/hud_overlay.h), inside the view.
  EXPECT_EQ(m[1].x, 9);
  EXPECT_EQ(m[1].y, 9);
  EXPECT_GT(m[1].width, 0);
  EXPECT_LT(m[1].x + m[1].width, m[0].x);
}

}  // namespace
}  // namespace rotorlab
