#include "render/image/image_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "tests/support/golden.h"

namespace rotorlab {
namespace {

Image flat(int w, int h, uint8_t v) {
  Image image(w, h);
  for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = (i % 4 == 3) ? 255 : v;
  return image;
}

TEST(ImageCompare, IdenticalImagesMatchWithInfinitePsnr) {
  const Image a = flat(10, 10, 100);
  const CompareResult r = compare_images(a, a);
  EXPECT_TRUE(r.matches);
  EXPECT_EQ(r.differing_pixels, 0);
  EXPECT_TRUE(std::isinf(r.psnr_db));
}

TEST(ImageCompare, SmallNoiseEverywhereMatches) {
  // Every pixel off by 3 levels (rasteriser rounding): within the default tolerance of 16.
  const Image a = flat(20, 10, 100);
  const Image b = flat(20, 10, 103);
  const CompareResult r = compare_images(a, b);
  EXPECT_TRUE(r.matches);
  EXPECT_EQ(r.max_difference, 3);
  // MSE = 9 -> PSNR = 10 log10(255^2 / 9) = 38.59 dB.
  EXPECT_NEAR(r.psnr_db, 10.0 * std::log10(65025.0 / 9.0), 1e-9);
}

TEST(ImageCompare, CompactBigChangeFails) {
  // 320x180 with a 20x20 block changed by 200: 400 pixels = 0.69 % > 0.5 %.
  const Image a = flat(320, 180, 50);
  Image b = a;
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) b.pixel(100 + x, 50 + y)[1] = 250;
  }
  const CompareResult r = compare_images(b, a);
  EXPECT_FALSE(r.matches);
  EXPECT_EQ(r.differing_pixels, 400);
  EXPECT_NEAR(r.differing_fraction, 400.0 / (320.0 * 180.0), 1e-12);
  EXPECT_EQ(r.max_difference, 200);
  // The same block is accepted by a looser fraction.
  EXPECT_TRUE(compare_images(b, a, {16, 0.01}).matches);
}

// Marks pixels (x, y) of a w x h mask.
std::vector<bool> mask(int w, int h, const std::vector<std::pair<int, int>>& set) {
  std::vector<bool> m(size_t(w) * size_t(h), false);
  for (const auto& [x, y] : set) m[size_t(y) * size_t(w) + size_t(x)] = true;
  return m;
}

TEST(ImageCompare, RegionsAreEightConnected) {
  // A diagonal staircase of 5 pixels touches only at corners: one region. A lone pixel two columns
  // away from it is another.
  EXPECT_EQ(largest_region_px(mask(10, 6, {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {6, 4}}), 10, 6), 5);
  // Two 2x2 blocks with one empty column between them stay apart; the image edge does not wrap
  // (pixel 9 of row 0 and pixel 0 of row 1 are neighbours in memory only).
  EXPECT_EQ(largest_region_px(mask(10, 6, {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {3, 0}, {4, 0}, {3, 1}, {4, 1}}), 10, 6), 4);
  EXPECT_EQ(largest_region_px(mask(10, 6, {{9, 0}, {0, 1}}), 10, 6), 1);
  EXPECT_EQ(largest_region_px(mask(10, 6, {}), 10, 6), 0);
}

TEST(ImageCompare, ConnectedRegionBeyondTheLimitFailsWhereScatteredPixelsMatch) {
  // 320x180: 200 isolated changed pixels (every 4th pixel of every 4th row: 0.35 %) match under a
  // 20-pixel region limit; a 5x5 block (25 pixels, 0.04 %) fails it, a 4x5 block (20) is at the limit.
  const Image a = flat(320, 180, 50);
  CompareOptions o;
  o.max_region_px = 20;
  Image scattered = a;
  for (int k = 0; k < 200; ++k) scattered.pixel(4 * (k % 80), 4 * (k / 80))[0] = 250;
  const CompareResult s = compare_images(scattered, a, o);
  EXPECT_TRUE(s.matches) << s.summary();
  EXPECT_EQ(s.largest_region_px, 1);
  for (int width : {4, 5}) {
    Image block = a;
    for (int y = 0; y < 5; ++y) {
      for (int x = 0; x < width; ++x) block.pixel(100 + x, 50 + y)[2] = 250;
    }
    const CompareResult r = compare_images(block, a, o);
    EXPECT_EQ(r.largest_region_px, 5 * width);
    EXPECT_EQ(r.matches, width == 4) << r.summary();
    EXPECT_TRUE(compare_images(block, a).matches);  // no region limit by default (rotorlab compare)
  }
}

TEST(ImageCompare, ToleranceIsInclusive) {
  const Image a = flat(4, 4, 10);
  const Image b = flat(4, 4, 26);  // difference exactly 16
  EXPECT_EQ(compare_images(a, b, {16, 0.0}).differing_pixels, 0);
  EXPECT_EQ(compare_images(a, b, {15, 0.0}).differing_pixels, 16);
}

TEST(ImageCompare, AlphaCountsAsAChannel) {
  const Image a = flat(2, 2, 10);
  Image b = a;
  b.pixel(0, 0)[3] = 0;
  EXPECT_EQ(compare_images(a, b, {16, 0.0}).differing_pixels, 1);
}

TEST(ImageCompare, SizeMismatchIsReportedNotMatched) {
  const CompareResult r = compare_images(flat(4, 4, 0), flat(4, 5, 0));
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.matches);
  EXPECT_NE(r.summary().find("size"), std::string::npos);
}

TEST(ImageCompare, DiffImageIsRedWhereDifferentAndDimElsewhere) {
  const Image a = flat(3, 1, 200);
  Image b = a;
  b.pixel(1, 0)[0] = 0;  // red channel off by 200
  const Image d = diff_image(a, b, 16);
  EXPECT_EQ(d.pixel(1, 0)[0], 255);  // 128 + 200, clamped
  EXPECT_EQ(d.pixel(1, 0)[1], 0);
  // Unchanged grey 200 -> luma 200 -> dimmed to 30 % = 60.
  EXPECT_EQ(d.pixel(0, 0)[0], 60);
  EXPECT_EQ(d.pixel(0, 0)[1], 60);
  EXPECT_EQ(d.pixel(2, 0)[3], 255);
}

TEST(Golden, MissingBaselineFailsWithHowToCreate) {
  if (testing::updating_goldens()) GTEST_SKIP() << "would create the baseline";
  const ::testing::AssertionResult r = testing::expect_matches_golden(flat(4, 4, 0), "no_such_golden_xyz");
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("ROTORLAB_UPDATE_GOLDEN=1"), std::string::npos);
}

}  // namespace
}  // namespace rotorlab
