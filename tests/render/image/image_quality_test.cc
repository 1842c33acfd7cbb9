#include "render/image/image_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace rotorlab {
namespace {

void fill(Image& im, int x, int y, uint8_t v) {
  uint8_t* p = im.pixel(x, y);
  p[0] = p[1] = p[2] = v;
  p[3] = 255;
}

TEST(ImageQuality, BoxDownsampleAveragesEachBlock) {
  Image checker(8, 4);  // black/white pixels: every 2x2 and 4x4 block averages to half grey
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 8; ++x) fill(checker, x, y, (x + y) % 2 ? 255 : 0);
  }
  const Image half = box_downsample(checker, 2);
  ASSERT_EQ(half.width, 4);
  ASSERT_EQ(half.height, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_EQ(half.pixel(x, y)[0], 128);  // 510 / 4 = 127.5, rounded
  }
  EXPECT_EQ(box_downsample(checker, 4).pixel(1, 0)[1], 128);
  EXPECT_THROW(box_downsample(checker, 3), std::invalid_argument);
}

TEST(ImageQuality, MaskedPsnrOfAConstantErrorIsTheFormula) {
  Image a(10, 10), b(10, 10);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) {
      fill(a, x, y, 100);
      fill(b, x, y, x < 5 ? 110 : 100);  // an error of 10 levels on the left half only
    }
  }
  std::vector<bool> left(100, false);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 5; ++x) left[size_t(y * 10 + x)] = true;
  }
  const double expected_left = 10.0 * std::log10(255.0 * 255.0 / 100.0);   // MSE 100
  const double expected_whole = 10.0 * std::log10(255.0 * 255.0 / 50.0);   // MSE 50 over all
  EXPECT_NEAR(masked_psnr_db(a, b, left), expected_left, 1e-9);
  EXPECT_NEAR(masked_psnr_db(a, b, {}), expected_whole, 1e-9);
  std::vector<bool> right(100, false);
  for (size_t i = 0; i < 100; ++i) right[i] = !left[i];
  EXPECT_TRUE(std::isinf(masked_psnr_db(a, b, right)));
  EXPECT_TRUE(std::isnan(masked_psnr_db(a, b, std::vector<bool>(100, false))));
}

TEST(ImageQuality, EdgeMaskIsTheStepAndOnePixelAround) {
  Image step(10, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 10; ++x) fill(step, x, y, x < 5 ? 20 : 220);
  }
  const std::vector<bool> mask = edge_mask(step);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 10; ++x) {
      EXPECT_EQ(mask[size_t(y * 10 + x)], x >= 3 && x <= 6) << x << "," << y;  // 4|5 step, grown by one
    }
  }
  Image soft = step;  // steps of 20 levels stay below the default threshold of 24
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 10; ++x) fill(soft, x, y, static_cast<uint8_t>(20 * x));
  }
  for (bool m : edge_mask(soft)) EXPECT_FALSE(m);
}

}  // namespace
}  // namespace rotorlab
