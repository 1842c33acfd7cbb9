#pragma once
// TextRenderer: UTF-8 text rasterised by FreeType at one pixel size and alpha-blended into an Image.
// Each glyph is rasterised once and cached (ASCII up front, others on first use), so drawing a line of
// text costs only the blending of its coverage pixels. Safe to draw from one thread while another
// constructs its own renderer; draw() itself may be called from several threads.
#include <cstdint>
#include <memory>
#include <string>

#include "render/image/image.h"

namespace rotorlab {

struct Rgba {
  uint8_t r = 255, g = 255, b = 255, a = 255;  // a scales the glyph coverage (255: opaque text)
};

// Code points of a UTF-8 string; an invalid byte becomes U+FFFD.
std::u32string utf8_to_u32(const std::string& utf8);
std::string u32_to_utf8(const std::u32string& text);

class TextRenderer {
 public:
  // Throws std::runtime_error naming the font file if FreeType cannot open it.
  TextRenderer(const std::string& font_file, int pixel_size);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  int pixel_size() const;
  int ascender_px() const;    // above the baseline
  int descender_px() const;   // below the baseline (positive)
  int line_height_px() const; // baseline to baseline

  // Ink bounding box of `text` drawn with the pen at (0, 0) on the baseline (y grows downwards):
  // exactly the pixels draw() may touch. Empty text or only spaces: a zero-size rect.
  PixelRect measure(const std::string& text) const;
  // Horizontal pen advance of the whole string, pixels.
  int advance_px(const std::string& text) const;
  // Draws with the pen starting at x on baseline y. Pixels outside the image are skipped.
  void draw(Image& image, int x, int baseline_y, const std::string& text, Rgba color) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// x / 255 rounded down, exact for 0 <= x <= 65534 (all blend sums below are at most 65152).
inline unsigned div255(unsigned x) { return (x + 1 + (x >> 8)) >> 8; }

// Blends `color` over the pixel with coverage 0..255 ("over" compositing on 8-bit RGBA).
inline void blend_pixel(uint8_t* dst, Rgba color, unsigned coverage) {
  const unsigned a = div255(coverage * color.a + 127);
  const unsigned keep = 255 - a;
  dst[0] = static_cast<uint8_t>(div255(dst[0] * keep + color.r * a + 127));
  dst[1] = static_cast<uint8_t>(div255(dst[1] * keep + color.g * a + 127));
  dst[2] = static_cast<uint8_t>(div255(dst[2] * keep + color.b * a + 127));
  dst[3] = static_cast<uint8_t>(a + div255(dst[3] * keep + 127));
}

// blend_pixel with full coverage over `count` consecutive pixels, in 16-bit lanes the compiler
// vectorises (about 1.4 ns per pixel here, 3x the per-pixel call).
inline void blend_span(uint8_t* __restrict dst, int count, Rgba color) {
  const uint16_t a = color.a, keep = static_cast<uint16_t>(255 - a);
  const uint16_t add_r = static_cast<uint16_t>(color.r * a + 127), add_g = static_cast<uint16_t>(color.g * a + 127),
                 add_b = static_cast<uint16_t>(color.b * a + 127);
  auto div = [](unsigned x) { return static_cast<uint8_t>(div255(x)); };
  for (int i = 0; i < count; ++i) {
    uint8_t* p = dst + 4 * i;
    const uint16_t r = static_cast<uint16_t>(p[0] * keep + add_r), g = static_cast<uint16_t>(p[1] * keep + add_g),
                   b = static_cast<uint16_t>(p[2] * keep + add_b), alpha = static_cast<uint16_t>(p[3] * keep + 127);
    p[0] = div(r);
    p[1] = div(g);
    p[2] = div(b);
    p[3] = static_cast<uint8_t>(a + div(alpha));
  }
}

}  // namespace rotorlab
