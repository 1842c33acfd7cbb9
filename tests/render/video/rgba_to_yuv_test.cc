#include "render/video/rgba_to_yuv.h"

#include <gtest/gtest.h>

extern "C" {
#include <libswscale/swscale.h>
}

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <random>

namespace rotorlab {
namespace {

// Three planes as libav allocates them: rows 64-byte aligned with padding after the last (swscale's SIMD
// stores run past the row's end).
struct Planes {
  int width, height;
  int strides[3];
  std::vector<uint8_t> data[3];
  Planes(int w, int h) : width(w), height(h) {
    for (int p = 0; p < 3; ++p) {
      const int pw = p == 0 ? w : w / 2, ph = p == 0 ? h : h / 2;
      strides[p] = (pw + 63) / 64 * 64;
      data[p].assign(size_t(strides[p]) * size_t(ph) + 256, 0);
    }
  }
  uint8_t* planes[3] = {};
  uint8_t* const* pointers() {
    for (int p = 0; p < 3; ++p) planes[p] = data[p].data();
    return planes;
  }
  void convert_with(RgbaToYuv420& converter, const Image& image) { converter.convert(image, pointers(), strides); }
  // Plane p's pixels, row after row (without the padding).
  std::vector<uint8_t> pixels(int p) const {
    const int pw = p == 0 ? width : width / 2, ph = p == 0 ? height : height / 2;
    std::vector<uint8_t> out;
    for (int y = 0; y < ph; ++y) out.insert(out.end(), data[p].begin() + long(y) * strides[p], data[p].begin() + long(y) * strides[p] + pw);
    return out;
  }
};

// The reference: swscale converting the whole frame in one call, with the encoder's settings (its flags,
// BT.709, full-range RGB to limited-range YUV).
Planes whole_frame(const Image& image) {
  Planes out(image.width, image.height);
  SwsContext* c = sws_getContext(image.width, image.height, AV_PIX_FMT_RGBA, image.width, image.height,
                                 AV_PIX_FMT_YUV420P, RgbaToYuv420::sws_flags(), nullptr, nullptr, nullptr);
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(c, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  const uint8_t* src[1] = {image.rgba.data()};
  const int src_stride[1] = {image.width * 4};
  sws_scale(c, src, src_stride, 0, image.height, out.pointers(), out.strides);
  sws_freeContext(c);
  return out;
}

// Rows [first, last) of `image` (clipped to it) filled with noise: every bit of a converted row depends on them.
void scribble(Image& image, int first, int last, std::mt19937& rng) {
  first = std::clamp(first, 0, image.height);
  last = std::clamp(last, 0, image.height);
  for (int y = first; y < last; ++y) {
    for (int x = 0; x < image.width * 4; ++x) image.rgba[size_t(y) * size_t(image.width) * 4 + size_t(x)] = uint8_t(rng());
  }
}

// Frame after frame with bands of rows changed (at the top and bottom edges, across tile borders, single
// rows, two bands a tile apart, everything, nothing): each conversion equals the whole frame's byte for byte.
void expect_equal_to_whole_frames(int w, int h) {
  std::mt19937 rng(16);
  Image image(w, h);
  scribble(image, 0, h, rng);
  RgbaToYuv420 converter(w, h);
  Planes planes(w, h);
  const std::vector<std::vector<std::pair<int, int>>> changes = {
      {},         {{0, 1}},   {{h - 1, h}}, {{15, 17}}, {{40, 41}, {70, 90}}, {{0, h}},  {},
      {{3, 5}},   {{31, 33}}, {{h - 20, h - 3}}, {{16, 32}, {48, 64}}, {{100, 102}},
      {{0, h}},   {{0, h}},   {},           {{5, 9}},   {},                   {{0, h}},  {},
      {{60, 61}}, {},         {{0, 1}},     {},         {{h - 2, h}}};  // moving, then still again
  std::vector<std::vector<std::pair<int, int>>> all = changes;
  for (int k = 0; k < 24; ++k) {  // bands of random places and heights: more run heights than contexts kept
    const int first = int(rng() % unsigned(h)), rows = 1 + int(rng() % unsigned(std::max(1, h / 3)));
    all.push_back({{first, first + rows}});
  }
  for (size_t k = 0; k < all.size(); ++k) {
    for (const auto& [first, last] : all[k]) scribble(image, first, last, rng);
    planes.convert_with(converter, image);
    const Planes expected = whole_frame(image);
    for (int p = 0; p < 3; ++p) {
      EXPECT_TRUE(planes.pixels(p) == expected.pixels(p)) << w << "x" << h << ", frame " << k << ", plane " << p;
    }
  }
}

TEST(RgbaToYuv420, ChangedRowsOnlyGiveTheWholeFramesConversion) {
  expect_equal_to_whole_frames(320, 180);  // 180 rows: the last tile is 4 rows
  expect_equal_to_whole_frames(1280, 720);
  expect_equal_to_whole_frames(64, 6);  // shorter than a tile and its margins
}

// BT.709 (ITU-R BT.709-6 table 4) from full-range RGB to limited-range Y'CbCr, 8 bits: Y' 16..235, Cb/Cr 16..240.
Eigen::Vector3d bt709_limited(double r, double g, double b) {
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  return {16.0 + 219.0 * y / 255.0, 128.0 + 224.0 * (b - y) / (1.8556 * 255.0), 128.0 + 224.0 * (r - y) / (1.5748 * 255.0)};
}

// Each luma sample is its pixel's Y', each chroma sample the mean of its 2x2 pixels' (the formula is linear:
// the chroma of their mean colour), within a level of rounding, on noise where any other filter is levels off.
TEST(RgbaToYuv420, LumaPerPixelAndChromaTheMeanOfEach2x2Block) {
  const int w = 64, h = 32;
  std::mt19937 rng(7);
  Image image(w, h);
  scribble(image, 0, h, rng);
  RgbaToYuv420 converter(w, h);
  Planes planes(w, h);
  planes.convert_with(converter, image);
  const std::vector<uint8_t> luma = planes.pixels(0), cb = planes.pixels(1), cr = planes.pixels(2);
  const auto rgb = [&](int x, int y) {
    const uint8_t* p = &image.rgba[(size_t(y) * size_t(w) + size_t(x)) * 4];
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  double worst_luma = 0.0, worst_chroma = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d c = rgb(x, y);
      worst_luma = std::max(worst_luma, std::abs(luma[size_t(y * w + x)] - bt709_limited(c.x(), c.y(), c.z()).x()));
    }
  }
  for (int y = 0; y < h / 2; ++y) {
    for (int x = 0; x < w / 2; ++x) {
      const Eigen::Vector3d mean = (rgb(2 * x, 2 * y) + rgb(2 * x + 1, 2 * y) + rgb(2 * x, 2 * y + 1) + rgb(2 * x + 1, 2 * y + 1)) / 4.0;
      const Eigen::Vector3d expected = bt709_limited(mean.x(), mean.y(), mean.z());
      const size_t i = size_t(y * (w / 2) + x);
      worst_chroma = std::max({worst_chroma, std::abs(cb[i] - expected.y()), std::abs(cr[i] - expected.z())});
    }
  }
  EXPECT_LE(worst_luma, 1.0);
  EXPECT_LE(worst_chroma, 1.0);
}

TEST(RgbaToYuv420, ConvertsTheChangedTilesOnly) {
  std::mt19937 rng(3);
  Image image(320, 180);
  scribble(image, 0, 180, rng);
  RgbaToYuv420 converter(320, 180);
  Planes planes(320, 180);
  planes.convert_with(converter, image);
  EXPECT_EQ(converter.rows_converted(), 180);  // the first frame: all
  planes.convert_with(converter, image);
  EXPECT_EQ(converter.rows_converted(), 180);  // nothing changed
  image.rgba[size_t(20) * 320 * 4 + 7] ^= 1;   // one byte of row 20: its tile, rows 16..31, as a run of 64
  planes.convert_with(converter, image);
  EXPECT_EQ(converter.rows_converted(), 180 + RgbaToYuv420::kRunQuantumRows);
  image.rgba.back() ^= 1;  // the last row: the short last tile, rows 176..179
  planes.convert_with(converter, image);
  EXPECT_EQ(converter.rows_converted(), 180 + RgbaToYuv420::kRunQuantumRows + 4);
  EXPECT_EQ(converter.rows_seen(), 4 * 180);
}

TEST(RgbaToYuv420, RefusesOddSizesAndFramesOfAnotherSize) {
  EXPECT_THROW(RgbaToYuv420(321, 180), std::invalid_argument);
  EXPECT_THROW(RgbaToYuv420(320, 0), std::invalid_argument);
  RgbaToYuv420 converter(320, 180);
  Planes planes(320, 180);
  EXPECT_THROW(planes.convert_with(converter, Image(320, 182)), std::invalid_argument);
}

// A frame that changed in every tile is followed by kUnhashedFrames converted whole without hashing; the
// next is hashed (and converted whole, having nothing to compare with), and from the one after it only the
// changed tiles are converted again.
TEST(RgbaToYuv420, AfterAFrameChangedEverywhereConvertsWholeFramesUnhashedThenTilesAgain) {
  std::mt19937 rng(5);
  const int w = 320, h = 180, tiles = (h + RgbaToYuv420::kTileRows - 1) / RgbaToYuv420::kTileRows;
  Image image(w, h);
  scribble(image, 0, h, rng);
  RgbaToYuv420 converter(w, h);
  Planes planes(w, h);
  planes.convert_with(converter, image);  // first frame: hashed, converted whole
  scribble(image, 0, h, rng);
  planes.convert_with(converter, image);  // changed everywhere
  EXPECT_EQ(converter.tiles_hashed(), 2 * tiles);
  EXPECT_EQ(converter.rows_converted(), 2 * h);
  for (int k = 0; k < RgbaToYuv420::kUnhashedFrames; ++k) planes.convert_with(converter, image);  // unchanged
  EXPECT_EQ(converter.tiles_hashed(), 2 * tiles);
  EXPECT_EQ(converter.rows_converted(), (2 + RgbaToYuv420::kUnhashedFrames) * h);
  planes.convert_with(converter, image);  // hashed again, nothing to compare with
  EXPECT_EQ(converter.tiles_hashed(), 3 * tiles);
  EXPECT_EQ(converter.rows_converted(), (3 + RgbaToYuv420::kUnhashedFrames) * h);
  planes.convert_with(converter, image);  // compared: nothing changed
  EXPECT_EQ(converter.tiles_hashed(), 4 * tiles);
  EXPECT_EQ(converter.rows_converted(), (3 + RgbaToYuv420::kUnhashedFrames) * h);
  EXPECT_TRUE(planes.pixels(0) == whole_frame(image).pixels(0));
}

}  // namespace
}  // namespace rotorlab
