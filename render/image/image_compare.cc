#include "render/image/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace rotorlab {
namespace {

int channel_difference(const uint8_t* a, const uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int{a[c]} - int{b[c]}));
  return d;
}

void require_same_size(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
}

}  // namespace

std::string CompareResult::summary() const {
  if (!same_size) return "images differ in size";
  char line[256];
  std::snprintf(line, sizeof(line),
                "%s: %ld pixels (%.3f %%) differ beyond the tolerance, largest region %ld pixels, max difference %d, "
                "PSNR %.2f dB",
                matches ? "match" : "MISMATCH", differing_pixels, 100.0 * differing_fraction, largest_region_px,
                max_difference, psnr_db);
  return line;
}

double psnr_db(const Image& a, const Image& b) {
  require_same_size(a, b);
  double sum_sq = 0.0;
  const size_t n = a.rgba.size();
  for (size_t i = 0; i < n; i += 4) {
    for (size_t c = 0; c < 3; ++c) {
      const double d = int{a.rgba[i + c]} - int{b.rgba[i + c]};
      sum_sq += d * d;
    }
  }
  const double pixels = static_cast<double>(n / 4);
  if (sum_sq == 0.0 || pixels == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = sum_sq / (3.0 * pixels);
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

long largest_region_px(const std::vector<bool>& differs, int width, int height) {
  std::vector<bool> seen(differs.size(), false);
  std::vector<int> stack;
  long largest = 0;
  for (int start = 0; start < width * height; ++start) {
    if (!differs[size_t(start)] || seen[size_t(start)]) continue;
    long size = 0;
    seen[size_t(start)] = true;
    stack.push_back(start);
    while (!stack.empty()) {  // flood fill over the 8 neighbours
      const int p = stack.back();
      stack.pop_back();
      ++size;
      const int x = p % width, y = p / width;
      for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny) {
        for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) {
          const size_t n = size_t(ny) * size_t(width) + size_t(nx);
          if (differs[n] && !seen[n]) {
            seen[n] = true;
            stack.push_back(int(n));
          }
        }
      }
    }
    largest = std::max(largest, size);
  }
  return largest;
}

CompareResult compare_images(const Image& actual, const Image& expected, const CompareOptions& options) {
  CompareResult r;
  r.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!r.same_size) return r;
  std::vector<bool> differs(size_t(actual.width) * size_t(actual.height), false);
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const int d = channel_difference(actual.pixel(x, y), expected.pixel(x, y));
      r.max_difference = std::max(r.max_difference, d);
      if (d > options.tolerance) {
        ++r.differing_pixels;
        differs[size_t(y) * size_t(actual.width) + size_t(x)] = true;
      }
    }
  }
  const double pixels = static_cast<double>(actual.width) * static_cast<double>(actual.height);
  r.differing_fraction = pixels > 0 ? static_cast<double>(r.differing_pixels) / pixels : 0.0;
  r.largest_region_px = r.differing_pixels > 0 ? largest_region_px(differs, actual.width, actual.height) : 0;
  r.matches = r.differing_fraction <= options.max_fraction &&
              (options.max_region_px < 0 || r.largest_region_px <= options.max_region_px);
  r.psnr_db = psnr_db(actual, expected);
  return r;
}

Image diff_image(const Image& actual, const Image& expected, int tolerance) {
  require_same_size(actual, expected);
  Image out(actual.width, actual.height);
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const uint8_t* a = actual.pixel(x, y);
      uint8_t* o = out.pixel(x, y);
      const int d = channel_difference(a, expected.pixel(x, y));
      if (d > tolerance) {
        o[0] = static_cast<uint8_t>(std::min(255, 128 + d));  // red, brighter for larger differences
        o[1] = 0;
        o[2] = 0;
      } else {
        const int grey = (a[0] * 3 + a[1] * 6 + a[2]) / 10;  // luma, then dimmed to 30 %
        o[0] = o[1] = o[2] = static_cast<uint8_t>(grey * 3 / 10);
      }
      o[3] = 255;
    }
  }
  return out;
}

}  // namespace rotorlab
