#pragma once
// The parts of a frame `compare` leaves out: --mask rectangles, and with --view-only everything outside
// the 3D view (the scope panels) plus the HUD box, laid out as `render` lays them out (app/render_setup.h).
// Grading renders this way ignores the HUD's numbers and the panels' autoscaled axes.
#include <string>
#include <vector>

#include "render/image/image.h"
#include "render/image/image_compare.h"

namespace rotorlab {

// Rectangles from --mask X,Y,W,H (repeatable) and --view-only (needs --trajectory; takes --scene and
// --panels). Throws InputError naming the option and what is allowed.
std::vector<PixelRect> compare_masks(const std::vector<std::string>& args, int width_px, int height_px);

struct MaskedCompare {
  long compared_pixels = 0;   // pixels outside every mask
  long differing_pixels = 0;  // of those, beyond the tolerance
  double differing_fraction = 0.0;  // of the compared pixels
  int max_difference = 0;
  bool matches = false;
  bool masked = false;  // any mask given
  CompareResult whole;  // the unmasked metric's result when there are no masks
  std::string summary() const;
};

// compare_images over the pixels outside `masks`: the fraction is of the compared pixels only.
MaskedCompare compare_masked(const Image& a, const Image& b, const std::vector<PixelRect>& masks,
                             const CompareOptions& options);

}  // namespace rotorlab
