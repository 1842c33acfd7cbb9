#pragma once
// Image: 8-bit RGBA pixels, row 0 at the top (PNG order). Frames, stills, panels and golden images.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rotorlab {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0) {}
  uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4]; }
  const uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4]; }
};

// A rectangle in pixels, origin at the top-left.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

}  // namespace rotorlab
