#include "render/overlay/text_renderer.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "render/overlay/font_file.h"

namespace rotorlab {
namespace {

struct Ink {
  int count = 0;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive
  int max_red = 0;
};

Ink find_ink(const Image& image) {
  Ink ink;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.pixel(x, y);
      if (p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0) continue;
      ++ink.count;
      ink.x0 = std::min(ink.x0, x);
      ink.y0 = std::min(ink.y0, y);
      ink.x1 = std::max(ink.x1, x);
      ink.y1 = std::max(ink.y1, y);
      ink.max_red = std::max(ink.max_red, static_cast<int>(p[0]));
    }
  }
  return ink;
}

TEST(TextRenderer, InkStaysInsideTheMeasuredBox) {
  const TextRenderer font(font_file("DejaVu Sans", false), 24);
  for (const std::string text : {"Altitude 12.5 m", "speed 0.85 m/s", "gjpqy|", "t = 3.20 s", "90° ²"}) {
    Image image(400, 100);
    font.draw(image, 30, 60, text, Rgba{255, 255, 255, 255});
    const PixelRect box = font.measure(text);
    const Ink ink = find_ink(image);
    ASSERT_GT(ink.count, 20) << text;
    // None outside the box...
    EXPECT_GE(ink.x0, 30 + box.x) << text;
    EXPECT_GE(ink.y0, 60 + box.y) << text;
    EXPECT_LE(ink.x1, 30 + box.x + box.width - 1) << text;
    EXPECT_LE(ink.y1, 60 + box.y + box.height - 1) << text;
    // ...and the box is tight: ink reaches within a pixel of every edge.
    EXPECT_LE(ink.x0, 30 + box.x + 1) << text;
    EXPECT_LE(ink.y0, 60 + box.y + 1) << text;
    EXPECT_GE(ink.x1, 30 + box.x + box.width - 2) << text;
    EXPECT_GE(ink.y1, 60 + box.y + box.height - 2) << text;
  }
}

TEST(TextRenderer, WidthGrowsWithLength) {
  const TextRenderer font(font_file("DejaVu Sans", false), 20);
  const std::string sentence = "Hover at 1.5 m";
  int previous_advance = 0, previous_width = 0;
  for (size_t n = 1; n <= sentence.size(); ++n) {
    const std::string prefix = sentence.substr(0, n);
    EXPECT_GT(font.advance_px(prefix), previous_advance) << prefix;
    EXPECT_GE(font.measure(prefix).width, previous_width) << prefix;
    previous_advance = font.advance_px(prefix);
    previous_width = font.measure(prefix).width;
  }
  EXPECT_EQ(font.measure(" ").width, 0);
}

TEST(TextRenderer, CapHeightMatchesTheFontDesign) {
  // DejaVu Sans: cap height 1493 of 2048 font units (0.729 em), so an 'H' at 40 px is about 29 px tall
  // and sits on the baseline.
  const TextRenderer font(font_file("DejaVu Sans", false), 40);
  const PixelRect h = font.measure("H");
  EXPECT_NEAR(h.height, 0.729 * 40, 1.5);
  EXPECT_EQ(h.y + h.height, 0);
  EXPECT_GT(font.line_height_px(), 40);  // DejaVu's line gap is ~1.16 em
  EXPECT_NEAR(font.ascender_px() + font.descender_px(), 1.164 * 40, 2.0);
}

TEST(TextRenderer, BlendsWithTheColourAlpha) {
  // Half-transparent red over black: fully covered pixels become (128, 0, 0) with alpha 128.
  const TextRenderer font(font_file("DejaVu Sans", false), 48);
  Image image(200, 100);
  font.draw(image, 10, 80, "IH", Rgba{255, 0, 0, 128});
  EXPECT_EQ(find_ink(image).max_red, 128);
  // Over an opaque white pixel, full coverage of opaque black gives black and stays opaque.
  Image white(200, 100);
  std::fill(white.rgba.begin(), white.rgba.end(), 255);
  font.draw(white, 10, 80, "I", Rgba{0, 0, 0, 255});
  int darkest = 255;
  for (int y = 0; y < white.height; ++y) {
    for (int x = 0; x < white.width; ++x) {
      darkest = std::min(darkest, static_cast<int>(white.pixel(x, y)[0]));
      ASSERT_EQ(white.pixel(x, y)[3], 255);
    }
  }
  EXPECT_EQ(darkest, 0);
}

TEST(TextRenderer, ClipsAtTheImageEdges) {
  const TextRenderer font(font_file("DejaVu Sans", false), 30);
  Image image(40, 20);
  font.draw(image, -15, 10, "Wide text here", Rgba{});
  font.draw(image, 30, 35, "below", Rgba{});
  EXPECT_GT(find_ink(image).count, 0);
}

TEST(TextRenderer, Utf8) {
  EXPECT_EQ(utf8_to_u32("a\xC2\xB0z"), U"a\u00B0z");
  EXPECT_EQ(utf8_to_u32("\xE2\x80\x94"), U"\u2014");
  EXPECT_EQ(utf8_to_u32("x\xFFy"), U"x\uFFFDy");
  EXPECT_EQ(utf8_to_u32("\xC2"), U"\uFFFD");  // cut short
  EXPECT_EQ(u32_to_utf8(U"m/s\u00B2 \u2014 \U0001F681"), "m/s\xC2\xB2 \xE2\x80\x94 \xF0\x9F\x9A\x81");
}

TEST(TextRenderer, MissingFontNamesTheFile) {
  try {
    TextRenderer font("/no/such/font.ttf", 12);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/font.ttf"), std::string::npos);
  }
}

}  // namespace
}  // namespace rotorlab
