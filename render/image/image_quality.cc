#include "render/image/image_quality.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rotorlab {
namespace {

double luma(const uint8_t* p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; }

}  // namespace

Image box_downsample(const Image& image, int factor) {
  if (factor < 1 || image.width % factor != 0 || image.height % factor != 0) {
    throw std::invalid_argument("box_downsample: " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " is not a multiple of " + std::to_string(factor));
  }
  Image out(image.width / factor, image.height / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        for (int dx = 0; dx < factor; ++dx) {
          const uint8_t* p = image.pixel(x * factor + dx, y * factor + dy);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      }
      uint8_t* o = out.pixel(x, y);
      for (int c = 0; c < 4; ++c) o[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

std::vector<bool> edge_mask(const Image& reference, double threshold) {
  const int w = reference.width, h = reference.height;
  std::vector<bool> edge(size_t(w) * size_t(h), false);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double l = luma(reference.pixel(x, y));
      const bool right = x + 1 < w && std::abs(luma(reference.pixel(x + 1, y)) - l) > threshold;
      const bool down = y + 1 < h && std::abs(luma(reference.pixel(x, y + 1)) - l) > threshold;
      if (right) edge[size_t(y) * size_t(w) + size_t(x)] = edge[size_t(y) * size_t(w) + size_t(x + 1)] = true;
      if (down) edge[size_t(y) * size_t(w) + size_t(x)] = edge[size_t(y + 1) * size_t(w) + size_t(x)] = true;
    }
  }
  std::vector<bool> grown = edge;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!edge[size_t(y) * size_t(w) + size_t(x)]) continue;
      for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny) {
        for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) grown[size_t(ny) * size_t(w) + size_t(nx)] = true;
      }
    }
  }
  return grown;
}

double masked_psnr_db(const Image& a, const Image& b, const std::vector<bool>& mask) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("masked_psnr_db: sizes differ");
  const size_t pixels = size_t(a.width) * size_t(a.height);
  if (!mask.empty() && mask.size() != pixels) throw std::invalid_argument("masked_psnr_db: mask size differs");
  double sum = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < pixels; ++i) {
    if (!mask.empty() && !mask[i]) continue;
    for (size_t c = 0; c < 3; ++c) {
      const double d = double(a.rgba[4 * i + c]) - double(b.rgba[4 * i + c]);
      sum += d * d;
    }
    ++count;
  }
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  if (sum == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = sum / (3.0 * double(count));
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace rotorlab
