#include "render/overlay/text_renderer.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace rotorlab {

std::u32string utf8_to_u32(const std::string& utf8) {
  std::u32string out;
  for (size_t i = 0; i < utf8.size();) {
    const auto byte = static_cast<unsigned char>(utf8[i]);
    const int extra = byte < 0x80 ? 0 : (byte >> 5) == 0x6 ? 1 : (byte >> 4) == 0xE ? 2 : (byte >> 3) == 0x1E ? 3 : -1;
    char32_t c = extra == 0 ? byte : extra == 1 ? (byte & 0x1Fu) : extra == 2 ? (byte & 0x0Fu) : (byte & 0x07u);
    bool ok = extra >= 0 && i + static_cast<size_t>(extra) < utf8.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(utf8[i + static_cast<size_t>(k)]);
      ok = (next & 0xC0u) == 0x80u;
      c = (c << 6) | (next & 0x3Fu);
    }
    out.push_back(ok ? c : U'\uFFFD');
    i += ok ? static_cast<size_t>(extra) + 1 : 1;
  }
  return out;
}

std::string u32_to_utf8(const std::u32string& text) {
  std::string out;
  for (const char32_t c : text) {
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

struct TextRenderer::Impl {
  struct Glyph {
    int left = 0, top = 0;        // bitmap offset from the pen: right, and up from the baseline
    int width = 0, rows = 0;
    int advance = 0;              // pixels
    std::vector<uint8_t> coverage;  // rows x width
  };

  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int size = 0;
  std::array<Glyph, 128> ascii;
  mutable std::mutex mutex;  // guards `others` and the FreeType face after construction
  mutable std::unordered_map<char32_t, Glyph> others;

  Glyph rasterise(char32_t c) const {
    Glyph g;
    // Light hinting: crisp stems at small sizes without distorting the letter shapes.
    if (FT_Load_Char(face, c, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) return g;
    const FT_GlyphSlot slot = face->glyph;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = static_cast<int>(slot->bitmap.width);
    g.rows = static_cast<int>(slot->bitmap.rows);
    g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    g.coverage.resize(static_cast<size_t>(g.width) * static_cast<size_t>(g.rows));
    for (int y = 0; y < g.rows; ++y) {
      const unsigned char* row = slot->bitmap.buffer + y * slot->bitmap.pitch;
      std::copy(row, row + g.width, g.coverage.begin() + static_cast<std::ptrdiff_t>(y) * g.width);
    }
    return g;
  }

  const Glyph& glyph(char32_t c) const {
    if (c < 128) return ascii[c];
    std::lock_guard<std::mutex> lock(mutex);
    auto it = others.find(c);
    if (it == others.end()) it = others.emplace(c, rasterise(c)).first;
    return it->second;  // unordered_map references survive later insertions
  }
};

TextRenderer::TextRenderer(const std::string& font_file, int pixel_size) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library) != 0) throw std::runtime_error("FreeType failed to start");
  if (FT_New_Face(impl_->library, font_file.c_str(), 0, &impl_->face) != 0) {
    FT_Done_FreeType(impl_->library);
    throw std::runtime_error(font_file + ": cannot load this font (install fonts-dejavu-core)");
  }
  impl_->size = std::max(1, pixel_size);
  FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(impl_->size));
  for (char32_t c = 32; c < 127; ++c) impl_->ascii[c] = impl_->rasterise(c);
}

TextRenderer::~TextRenderer() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->library);
}

int TextRenderer::pixel_size() const { return impl_->size; }
int TextRenderer::ascender_px() const { return static_cast<int>((impl_->face->size->metrics.ascender + 63) >> 6); }
int TextRenderer::descender_px() const { return static_cast<int>((-impl_->face->size->metrics.descender + 63) >> 6); }
int TextRenderer::line_height_px() const { return static_cast<int>((impl_->face->size->metrics.height + 32) >> 6); }

PixelRect TextRenderer::measure(const std::string& text) const {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool any = false;
  int pen = 0;
  for (const char32_t c : utf8_to_u32(text)) {
    const Impl::Glyph& g = impl_->glyph(c);
    if (g.width > 0 && g.rows > 0) {
      const int gx0 = pen + g.left, gy0 = -g.top;
      x0 = any ? std::min(x0, gx0) : gx0;
      y0 = any ? std::min(y0, gy0) : gy0;
      x1 = any ? std::max(x1, gx0 + g.width) : gx0 + g.width;
      y1 = any ? std::max(y1, gy0 + g.rows) : gy0 + g.rows;
      any = true;
    }
    pen += g.advance;
  }
  return any ? PixelRect{x0, y0, x1 - x0, y1 - y0} : PixelRect{};
}

int TextRenderer::advance_px(const std::string& text) const {
  int pen = 0;
  for (const char32_t c : utf8_to_u32(text)) pen += impl_->glyph(c).advance;
  return pen;
}

void TextRenderer::draw(Image& image, int x, int baseline_y, const std::string& text, Rgba color) const {
  int pen = x;
  for (const char32_t c : utf8_to_u32(text)) {
    const Impl::Glyph& g = impl_->glyph(c);
    const int gx = pen + g.left, gy = baseline_y - g.top;
    // Clip the glyph box to the image once, then blend row by row.
    const int cx0 = std::max(0, -gx), cy0 = std::max(0, -gy);
    const int cx1 = std::min(g.width, image.width - gx), cy1 = std::min(g.rows, image.height - gy);
    for (int y = cy0; y < cy1; ++y) {
      const uint8_t* src = &g.coverage[static_cast<size_t>(y) * static_cast<size_t>(g.width)];
      uint8_t* dst = image.pixel(gx + cx0, gy + y);
      for (int xx = cx0; xx < cx1; ++xx, dst += 4) {
        if (src[xx] != 0) blend_pixel(dst, color, src[xx]);
      }
    }
    pen += g.advance;
  }
}

}  // namespace rotorlab
