#pragma once
// Comparing a rendered image with a reference (golden-image tests, `rotorlab compare`).
//
// Metric: a pixel "differs" when its largest channel difference (R, G, B or A, 0..255) exceeds
// `tolerance`; the images match when the fraction of differing pixels is at most `max_fraction` and,
// when set, the largest 8-connected region of differing pixels has at most `max_region_px` pixels.
// PSNR over RGB is reported as well, for information.
//
// Why this and not PSNR or SSIM alone: software rasterisers (llvmpipe across Mesa versions and CPU
// vector widths), MSAA resolve and shadow-map filtering change edge pixels by a few levels, scattered
// over the whole frame. The per-pixel threshold absorbs that noise everywhere. A real change (a
// propeller moved, a wrong colour, a missing trail, a shifted camera) changes a compact set of pixels
// by far more than the threshold, and the allowed fraction is small enough (default 0.5 %) that a
// 320x180 golden (288 pixels) catches any change bigger than a 17x17 pixel blob. A global average such as
// PSNR cannot tell "noise everywhere" from "one part missing": both can give the same number.
// The fraction alone misses small real changes (a missing axis arrow, props 10 % smaller, spin directions
// swapped: 0.2-0.5 % at 320x180). Those change connected regions of 37 pixels and more, while rasteriser
// noise beyond the tolerance is isolated pixels, hence the region limit. A limit on the peak difference
// does not separate them: swapped spin colours change no pixel by more than 40 levels, as much as one
// isolated pixel of re-render drift on the flight golden does.
#include <string>
#include <vector>

#include "render/image/image.h"

namespace rotorlab {

struct CompareOptions {
  int tolerance = 16;          // max channel difference (0..255) a pixel may have and still match
  double max_fraction = 0.005; // fraction of pixels allowed to exceed the tolerance
  long max_region_px = -1;     // largest 8-connected region of differing pixels allowed; < 0: no limit
};

struct CompareResult {
  bool same_size = false;
  bool matches = false;
  long differing_pixels = 0;
  double differing_fraction = 0.0;
  int max_difference = 0;      // largest channel difference anywhere (0..255)
  long largest_region_px = 0;  // pixels in the largest 8-connected region of differing pixels
  double psnr_db = 0.0;        // RGB PSNR; +infinity for identical images
  std::string summary() const; // one line for messages and the compare command
};

CompareResult compare_images(const Image& actual, const Image& expected, const CompareOptions& options = {});

// Pixels in the largest 8-connected region of `differs` (row-major, width x height).
long largest_region_px(const std::vector<bool>& differs, int width, int height);

// Diff image (same size as `actual`): the actual image dimmed to a grey 30 %, with pixels beyond the
// tolerance painted red (brighter for larger differences) so the changed regions stand out.
Image diff_image(const Image& actual, const Image& expected, int tolerance);

// PSNR in dB between two same-size images over R, G, B (alpha ignored); +infinity if identical.
double psnr_db(const Image& a, const Image& b);

}  // namespace rotorlab
